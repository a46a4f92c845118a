#pragma once
// rcssserver3d's restricted vision (plugin/soccer/restrictedvisionperceptor/): what the head camera sees, in
// polar coordinates of the camera frame (x right, y forward, z up), within the field of view, with noise.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "roost/protocol/perception.hpp"
#include "roost/sim/rng.hpp"

namespace roost::sim {

struct VisionParams {
  double halfFovDeg = 60;    // horizontally and vertically
  double minDistance = 0.1;  // nothing closer is seen
  bool noise = true;
  double distanceSigma = 0.0965;  // percent of the distance
  double horizontalSigmaDeg = 0.1480;
  double verticalSigmaDeg = 0.1225;
};

// Distance, horizontal angle (atan2(y, x) - 90 deg, 0 ahead, positive left, in (-180, 180]) and vertical
// angle (90 deg - acos(z / d), positive up) of a point in the camera frame.
protocol::Polar toPolar(const Eigen::Vector3d& pointInCamera);

// Within +-halfFov on both angles and at least minDistance away.
bool inView(const protocol::Polar& polar, const VisionParams& params);

// The part of segment a-b (camera frame) inside the view: clipped by the planes of the horizontal field of
// view and by the planes tilted +-halfFov about the camera's x axis; nullopt when nothing is left.
std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> clipToView(const Eigen::Vector3d& a,
                                                                      const Eigen::Vector3d& b,
                                                                      const VisionParams& params);

// Gaussian noise on a polar coordinate: distance + d/100 * N(0, distanceSigma), angles + N(0, sigma).
protocol::Polar addNoise(const protocol::Polar& polar, Rng& rng, const VisionParams& params);

// Everything on the field that a camera could see, in field coordinates.
struct VisibleRobot {
  std::string team;
  int unum = 0;
  bool self = false;  // the observer's own body: its head is not reported
  // Head, right and left lower arm, right and left foot, in protocol::PlayerPart order.
  std::vector<std::pair<protocol::PlayerPart, Eigen::Vector3d>> parts;
};

struct VisibleWorld {
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();
  std::vector<VisibleRobot> robots;
};

// The See perceptor for one camera pose (field frame). cameraError is the fixed per-agent calibration offset
// added to every seen position in the camera frame; rng is used only when params.noise.
protocol::Vision see(const Eigen::Isometry3d& camera, const Eigen::Vector3d& cameraError,
                     const VisibleWorld& world, const VisionParams& params, Rng& rng);

}  // namespace roost::sim
