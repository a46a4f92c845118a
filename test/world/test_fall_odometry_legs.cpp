// FallOdometry computes the soles from the leg chains only, and only in the cycles whose result is used: the
// result must be the very bits of the whole-body forward kinematics every cycle that it replaced
// (Kinematics::forward, then Kinematics::sole).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <random>

#include <Eigen/Geometry>

#include "roost/robot/kinematics.hpp"
#include "roost/world/fall_odometry.hpp"

namespace roost::world {
namespace {

// The update as it was: every part's pose, then the sole of the foot with the larger force.
class WholeBodyReference {
 public:
  void reset() { lastSole_ = {}; }
  std::optional<Eigen::Vector2d> update(const BodyState& body) {
    const robot::BodyPoses poses = kinematics_.forward(body.joints());
    const Eigen::Quaterniond& q = body.orientation().orientation();
    const std::array<const FootContact*, 2> contacts{&body.leftFoot(), &body.rightFoot()};
    const std::array<robot::Foot, 2> feet{robot::Foot::kLeft, robot::Foot::kRight};
    std::optional<Eigen::Vector3d> moved;
    double strongest = 0;
    for (std::size_t f = 0; f < 2; ++f) {
      if (!contacts[f]->touching) {
        lastSole_[f].reset();
        continue;
      }
      const Eigen::Vector3d sole = q * kinematics_.sole(poses, feet[f]).translation();
      const double force = contacts[f]->force.norm();
      if (lastSole_[f] && force > strongest) {
        strongest = force;
        moved = *lastSole_[f] - sole;
      }
      lastSole_[f] = sole;
    }
    const double yaw = lastYaw_;
    lastYaw_ = body.orientation().frameYaw();
    if (!moved) return std::nullopt;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Vector2d level(c * moved->x() + s * moved->y(), -s * moved->x() + c * moved->y());
    return Eigen::Vector2d(level.y(), -level.x());
  }

 private:
  robot::Kinematics kinematics_{robot::BodyModel::forType(0)};
  std::array<std::optional<Eigen::Vector3d>, 2> lastSole_;
  double lastYaw_ = 0;
};

TEST(FallOdometryLegs, SameBitsAsTheWholeBodyKinematics) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-1.2, 1.2), rate(-200, 200), force(0, 60);
  BodyState body;
  FallOdometry legs;
  WholeBodyReference reference;
  int compared = 0;
  for (int cycle = 0; cycle < 3000; ++cycle) {
    for (std::size_t j = 0; j < robot::kHingeCount; ++j)
      body.setJointAngle(robot::jointAt(j), angle(rng));
    body.clearFootContacts();
    if (rng() % 5 != 0) body.setFootContact({"lf", {0, 0, 0}, {0, 0, force(rng)}});
    if (rng() % 5 != 0) body.setFootContact({"rf", {0, 0, 0}, {0, 0, force(rng)}});
    body.update(Eigen::Vector3d(rate(rng), rate(rng), rate(rng)), Eigen::Vector3d(0, 0, 9.81), 0.02);
    const auto a = legs.update(body);
    const auto b = reference.update(body);
    ASSERT_EQ(a.has_value(), b.has_value()) << "cycle " << cycle;
    if (!a) continue;
    ++compared;
    ASSERT_EQ(std::memcmp(a->data(), b->data(), sizeof(double) * 2), 0)
        << "cycle " << cycle << ": " << a->transpose() << " vs " << b->transpose();
  }
  EXPECT_GT(compared, 1000);
}

// Cycles whose result the caller does not need (needed = false) are skipped; the next needed cycle computes
// the sole it compares with from the angles kept, and gets the bits of the reference all the same.
TEST(FallOdometryLegs, SkippedCyclesChangeNothingInTheNeededOnes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-1.2, 1.2), rate(-200, 200), force(0, 60);
  BodyState body;
  FallOdometry lazy;
  WholeBodyReference reference;
  int compared = 0, afterSkip = 0;
  bool skipped = false;
  for (int cycle = 0; cycle < 3000; ++cycle) {
    for (std::size_t j = 0; j < robot::kHingeCount; ++j)
      body.setJointAngle(robot::jointAt(j), angle(rng));
    body.clearFootContacts();
    if (rng() % 5 != 0) body.setFootContact({"lf", {0, 0, 0}, {0, 0, force(rng)}});
    if (rng() % 5 != 0) body.setFootContact({"rf", {0, 0, 0}, {0, 0, force(rng)}});
    body.update(Eigen::Vector3d(rate(rng), rate(rng), rate(rng)), Eigen::Vector3d(0, 0, 9.81), 0.02);
    if (cycle % 400 == 399) {  // starting over: no sole to compare with in the next cycle
      lazy.reset();
      reference.reset();
    }
    const bool needed = rng() % 2 == 0;
    const auto a = lazy.update(body, needed);
    const auto b = reference.update(body);
    if (!needed) {
      EXPECT_FALSE(a) << "cycle " << cycle;
      skipped = true;
      continue;
    }
    ASSERT_EQ(a.has_value(), b.has_value()) << "cycle " << cycle;
    if (a) {
      ++compared;
      if (skipped) ++afterSkip;
      ASSERT_EQ(std::memcmp(a->data(), b->data(), sizeof(double) * 2), 0)
          << "cycle " << cycle << ": " << a->transpose() << " vs " << b->transpose();
    }
    skipped = false;
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(afterSkip, 200);
}

}  // namespace
}  // namespace roost::world
