// Checks the robot model and forward kinematics against rcssserver3d itself: in the recorded messages an
// agent sees its own lower arms and feet; computed from the same message's joint angles, the camera-relative
// polar coordinates must agree within the server's noise (calibration offset +-5 mm, angles ~0.15 deg,
// two printed decimals).

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "roost/protocol/perception_codec.hpp"
#include "roost/robot/kinematics.hpp"
#include "roost/sim/vision.hpp"

namespace roost::sim {
namespace {

using robot::BodyPartId;

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

TEST(RecordedFk, OwnLimbsSeenByRcssserver3dMatchForwardKinematics) {
  const std::string dir = std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/";
  const auto messages = readLines(dir + "server_to_agent.txt");
  const auto index = readLines(dir + "server_to_agent.index.tsv");
  ASSERT_EQ(index.size(), messages.size() + 1);
  const std::regex source(R"(server_to_agent_(\w+)_(\d+)\.txt)");
  const robot::Kinematics fk(robot::BodyModel::forType(0));
  int checked = 0;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(index[i + 1], m, source)) << index[i + 1];
    const std::string team = m[1];
    const int unum = std::stoi(m[2]);
    protocol::Perception p;
    ASSERT_TRUE(protocol::parsePerception(messages[i], p).ok()) << "line " << i + 1;
    if (!p.vision) continue;
    robot::JointArray q{};
    bool allJoints = true;
    for (std::size_t j = 0; j < robot::kHingeCount; ++j) {
      if (!p.jointAnglesDeg[j]) allJoints = false;
      q[j] = robot::degToRad(p.jointAnglesDeg[j].value_or(0));
    }
    if (!allJoints) continue;
    const robot::BodyPoses poses = fk.forward(q);
    const Eigen::Isometry3d toCamera = robot::Kinematics::camera(poses).inverse();
    for (const protocol::SeenPlayer& player : p.vision->players) {
      if (player.team != team || player.id != unum) continue;
      for (const protocol::SeenPlayerPart& part : player.parts) {
        const BodyPartId body = part.part == protocol::PlayerPart::kRLowerArm   ? BodyPartId::kRLowerArm
                                : part.part == protocol::PlayerPart::kLLowerArm ? BodyPartId::kLLowerArm
                                : part.part == protocol::PlayerPart::kRFoot     ? BodyPartId::kRFoot
                                : part.part == protocol::PlayerPart::kLFoot     ? BodyPartId::kLFoot
                                                                                : BodyPartId::kHead;
        ASSERT_NE(body, BodyPartId::kHead);
        const protocol::Polar expected = toPolar(toCamera * poses[body].translation());
        const std::string where =
            "line " + std::to_string(i + 1) + " " + std::string(robot::bodyPartName(body));
        EXPECT_NEAR(part.pos.distance, expected.distance, 0.01) << where;
        // Observed: at most 7 mm and 1.03 deg (the 5 mm calibration offset per axis at 0.25-0.5 m).
        EXPECT_NEAR(part.pos.horizontalDeg, expected.horizontalDeg, 1.5) << where;
        EXPECT_NEAR(part.pos.verticalDeg, expected.verticalDeg, 1.5) << where;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 60);
}

}  // namespace
}  // namespace roost::sim
