#pragma once
// Self localization: an extended Kalman filter over (x, y, heading) in the team's own frame.
//  - predict(): odometry (or the gyro's heading change) with proportional noise plus a small random walk;
//  - landmarks and goal posts: polar (range, bearing) measurements on the ground plane, gated by the
//    Mahalanobis distance of their innovation;
//  - field lines: each endpoint of a seen segment must lie on the field line it is associated with (nearest
//    line of matching direction under the current estimate, accepted only when unambiguous); lines carry no
//    identity, but they fix the heading and one coordinate whenever a single flag or none is in view, which
//    is most of the time with a 120 degree field of view;
//  - kidnapping: when the landmarks disagree with the estimate for several frames in a row (innovations
//    rejected, or a triangulation far outside the covariance), the filter restarts from triangulation.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "roost/world/field.hpp"
#include "roost/world/odometry.hpp"
#include "roost/world/pose2.hpp"
#include "roost/world/sightings.hpp"
#include "roost/world/triangulation.hpp"

namespace roost::world {

class SelfLocalizer {
 public:
  struct Params {
    MeasurementNoise noise;
    double landmarkGate = 13.8;  // chi-square, 2 dof, 99.9 %
    double lineGate = 10.8;      // chi-square, 1 dof, 99.9 %
    double lineSigma = 0.03;     // m, plus lineRelSigma times the endpoint distance
    double lineRelSigma = 0.01;
    double minLineLength = 0.4;
    double lineAngleGateDeg = 12;
    double lineAmbiguityRatio = 4;  // the best line must beat the second by this factor in squared residual
    // Motion noise: proportional to the motion, plus a random walk per second.
    double odometryTransRel = 0.15, odometryRotRel = 0.1;
    double walkPositionPerSec = 0.05;  // m / sqrt(s)
    double walkHeadingPerSec = 0.02;   // rad / sqrt(s)
    int kidnapFrames = 4;              // consecutive disagreeing vision frames before a restart
    double kidnapMahalanobis = 30;     // triangulation vs estimate, 3 dof
  };

  struct VisionResult {
    int landmarksAccepted = 0, landmarksRejected = 0;
    int linesAccepted = 0;
    bool reinitialized = false;
  };

  SelfLocalizer() : SelfLocalizer(Params{}) {}
  explicit SelfLocalizer(Params params) : params_(params) {}

  void reset(const Pose2& pose, const Eigen::Matrix3d& covariance);
  // Forget the pose: the next triangulation initialises the filter.
  void forget();

  void predict(const Odometry& odometry, double dt);
  // noiseScale multiplies every measurement sigma of this frame (a camera pose less certain than usual, as
  // while lying or getting up).
  VisionResult update(const std::vector<LandmarkSighting>& landmarks, const std::vector<LineSighting>& lines,
                      const Field& field, double noiseScale = 1.0);
  // Extra process noise (a fall, a collision).
  void inflate(const Eigen::Matrix3d& extra);
  // A position fix from elsewhere (e.g. a beam confirmation), as a plain linear update.
  void updatePosition(const Eigen::Vector2d& position, const Eigen::Matrix2d& covariance);

  bool initialized() const { return initialized_; }
  const Pose2& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return cov_; }
  // Latest triangulation of this frame, if there was one.
  const std::optional<PoseEstimate>& lastTriangulation() const { return triangulation_; }
  int disagreementFrames() const { return disagreement_; }
  const Params& params() const { return params_; }

 private:
  bool updateLandmark(const Eigen::Vector3d& known, const Eigen::Vector2d& local);
  int updateLine(const LineSighting& line, const Field& field);
  bool scalarUpdate(double residual, const Eigen::RowVector3d& h, double variance, double gate);

  Params params_;
  Pose2 pose_;
  Eigen::Matrix3d cov_ = Eigen::Matrix3d::Identity() * 100;
  bool initialized_ = false;
  int disagreement_ = 0;
  std::optional<PoseEstimate> triangulation_;
  double lineAngleGateDeg_ = -1, lineAngleGateSin_ = 0;  // sin of the gate, cached
  double noiseScale_ = 1;                                // of the frame being read
};

}  // namespace roost::world
