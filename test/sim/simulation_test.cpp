#include "roost/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>

#include "roost/robot/kinematics.hpp"

namespace roost::sim {
namespace {

using robot::BodyPartId;
using robot::JointId;

SimConfig quiet(std::uint64_t seed = 1) {
  SimConfig c;
  c.seed = seed;
  c.beamNoise = false;
  return c;
}

AgentId standingAgent(Simulation& sim, protocol::Side side = protocol::Side::kLeft, double x = -3,
                      double y = 0) {
  const AgentId a = sim.addAgent(0);
  sim.setTeam(a, 1, side, side == protocol::Side::kLeft ? "A" : "B");
  EXPECT_TRUE(sim.beam(a, x, y, 0));
  return a;
}

void holdZero(Simulation& sim, AgentId a) {
  const robot::JointArray q = sim.jointAngles(a);
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    sim.setJointVelocity(a, robot::jointAt(i), -10 * q[i]);
}

TEST(Simulation, PostureMatchesForwardKinematicsAndOdeAngles) {
  Simulation sim(quiet());
  const AgentId a = sim.addAgent(0);
  robot::JointArray q{};
  const double values[] = {0.5, -0.3, -1.0, 0.4, 0.6,  -0.5, -1.2, -0.6, -0.3, 0.7, -0.4,
                           0.2, 0.8,  -1.1, 0.3, -0.2, -0.5, -0.3, 0.4,  -0.9, 0.2, 0.1};
  for (std::size_t i = 0; i < robot::kHingeCount; ++i)
    q[i] = values[i];
  sim.setPosture(a, q);
  const robot::JointArray measured = sim.jointAngles(a);
  for (std::size_t i = 0; i < robot::kHingeCount; ++i) {
    EXPECT_NEAR(measured[i], q[i], 1e-9) << robot::kJoints[i].perceptor;
  }
  const robot::Kinematics fk(robot::BodyModel::forType(0));
  const robot::BodyPoses poses = fk.forward(q);
  const Eigen::Isometry3d torso = sim.partPose(a, BodyPartId::kTorso);
  for (std::size_t i = 0; i < robot::kBodyPartCount; ++i) {
    const BodyPartId part = robot::bodyPartAt(i);
    const Eigen::Isometry3d rel = torso.inverse() * sim.partPose(a, part);
    EXPECT_TRUE(rel.translation().isApprox(poses[part].translation(), 1e-9)) << robot::bodyPartName(part);
    EXPECT_TRUE(rel.linear().isApprox(poses[part].linear(), 1e-9)) << robot::bodyPartName(part);
  }
}

TEST(Simulation, SelfCollisionsAreDetectedButNeighboursAreNot) {
  Simulation sim(quiet());
  const AgentId a = sim.addAgent(0);
  EXPECT_TRUE(sim.selfCollisions(a).empty());  // zero pose
  robot::JointArray q{};
  q[robot::index(JointId::kLLeg2)] = robot::degToRad(-10);  // both legs rolled inwards: the feet overlap
  q[robot::index(JointId::kRLeg2)] = robot::degToRad(10);
  sim.setPosture(a, q);
  const auto pairs = sim.selfCollisions(a);
  ASSERT_FALSE(pairs.empty());
  bool feet = false;
  std::string names;
  for (const auto& [x, y] : pairs) {
    feet |= x == BodyPartId::kLFoot && y == BodyPartId::kRFoot;
    names += std::string(robot::bodyPartName(x)) + "-" + std::string(robot::bodyPartName(y)) + " ";
  }
  EXPECT_TRUE(feet) << names;
  // Bending the knee fully folds the shank against the thigh: neighbours, not a foul.
  q = {};
  q[robot::index(JointId::kLLeg4)] = robot::degToRad(-130);
  sim.setPosture(a, q);
  for (const auto& [x, y] : sim.selfCollisions(a)) {
    EXPECT_FALSE(x == BodyPartId::kLThigh && y == BodyPartId::kLShank);
  }
}

TEST(Simulation, NonFiniteInputIsRefusedWithAReason) {
  Simulation sim(quiet());
  const AgentId a = sim.addAgent(0);
  robot::JointArray q{};
  q[robot::index(JointId::kRLeg4)] = std::nan("");
  try {
    sim.setPosture(a, q);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rlj4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sim.place(a, {std::nan(""), 0, 0.4}, 0), std::invalid_argument);
  EXPECT_THROW(sim.setBall({0, 0, 0.042}, {INFINITY, 0, 0}), std::invalid_argument);
  EXPECT_THROW(sim.perceive(1234), std::out_of_range);
  // Nothing was changed: the robot still stands at its spawn point.
  sim.step();
  EXPECT_TRUE(sim.truth(a).torsoPosition.allFinite());
  EXPECT_LT((sim.ballPosition() - Eigen::Vector3d(0, 0, 0.042)).norm(), 2e-3);
}

TEST(Simulation, EveryRobotTypeStands) {
  for (int type = 0; type < robot::kRobotTypeCount; ++type) {
    Simulation sim(quiet());
    const AgentId a = sim.addAgent(type);
    sim.setTeam(a, 1, protocol::Side::kLeft, "A");
    sim.beam(a, -3, 0, 0);
    for (int i = 0; i < 250; ++i) {
      holdZero(sim, a);
      sim.step();
    }
    const robot::Kinematics fk(robot::BodyModel::forType(type));
    const double height = -fk.sole(fk.forward({}), robot::Foot::kLeft).translation().z();
    EXPECT_NEAR(sim.truth(a).torsoPosition.z(), height, 0.01) << "type " << type;
    EXPECT_GT((sim.truth(a).torsoOrientation * Eigen::Vector3d::UnitZ()).z(), 0.99) << "type " << type;
  }
}

// nao_hetero type 4: a toe on each foot (lj7, hinge about x at the seam), reported as HJ llj7/rlj7 and
// FRP lf1/rf1 (PROTOCOL.md), moved by lle7/rle7; the other types have no toe.
TEST(Simulation, Type4StandsOnFeetAndToesAndReportsItsToeJoints) {
  Simulation sim(quiet());
  const AgentId a = sim.addAgent(4);
  sim.setTeam(a, 1, protocol::Side::kLeft, "A");
  sim.beam(a, -3, 0, 0);
  const auto holdAll = [&] {
    const robot::JointArray q = sim.jointAngles(a);
    for (std::size_t i = 0; i < robot::kMaxJointCount; ++i)
      sim.setJointVelocity(a, robot::jointAt(i), -10 * q[i]);
  };
  for (int i = 0; i < 250; ++i) {
    holdAll();
    sim.step();
  }
  const robot::Kinematics fk(robot::BodyModel::forType(4));
  EXPECT_NEAR(sim.truth(a).torsoPosition.z(), -fk.sole(fk.forward({}), robot::Foot::kLeft).translation().z(),
              0.01);
  EXPECT_GT((sim.truth(a).torsoOrientation * Eigen::Vector3d::UnitZ()).z(), 0.99);
  protocol::Perception p = sim.perceive(a);
  for (const JointId toe : {JointId::kLLeg7, JointId::kRLeg7}) {
    ASSERT_TRUE(p.jointAnglesDeg[robot::index(toe)]) << robot::joint(toe).perceptor;
    EXPECT_NEAR(*p.jointAnglesDeg[robot::index(toe)], 0, 1.0);
  }
  double total = 0;
  std::set<std::string> names;
  for (const protocol::ForceResistance& f : p.forces) {
    names.insert(f.name);
    total += f.force.z();
    EXPECT_LT(f.center.norm(), 0.1) << f.name;  // on that part's sole
  }
  EXPECT_EQ(names, (std::set<std::string>{"lf", "rf", "lf1", "rf1"}));
  EXPECT_NEAR(total, robot::BodyModel::forType(4).totalMass() * 9.81, 1.0);
  // The toe's pose follows its joint: lift the left toe for 0.3 s.
  for (int i = 0; i < 15; ++i) {
    holdAll();
    sim.setJointVelocity(a, JointId::kLLeg7, 2.0);
    sim.step();
  }
  p = sim.perceive(a);
  EXPECT_GT(*p.jointAnglesDeg[robot::index(JointId::kLLeg7)], 20);
  EXPECT_NEAR(*p.jointAnglesDeg[robot::index(JointId::kRLeg7)], 0, 1.0);
  const Eigen::Isometry3d foot = sim.partPose(a, BodyPartId::kLFoot),
                          toe = sim.partPose(a, BodyPartId::kLToe);
  EXPECT_GT((foot.inverse() * toe).translation().z(), 0.005);  // the toe tip went up
  EXPECT_NEAR(robot::radToDeg(sim.jointAngles(a)[robot::index(JointId::kLLeg7)]),
              *p.jointAnglesDeg[robot::index(JointId::kLLeg7)], 1e-9);
  // Type 0 has no toes.
  const AgentId b = sim.addAgent(0);
  EXPECT_THROW(sim.partPose(b, BodyPartId::kLToe), std::out_of_range);
  EXPECT_FALSE(sim.perceive(b).jointAnglesDeg[robot::index(JointId::kLLeg7)]);
}

TEST(Simulation, StandingRobotPerceivesGravityAndItsWeightOnBothFeet) {
  Simulation sim(quiet());
  const AgentId a = standingAgent(sim);
  for (int i = 0; i < 150; ++i) {
    holdZero(sim, a);
    sim.step();
  }
  const protocol::Perception p = sim.perceive(a);
  ASSERT_TRUE(p.time);
  EXPECT_NEAR(*p.time, 150 * 0.02, 1e-9);
  ASSERT_TRUE(p.acceleration);
  EXPECT_NEAR(p.acceleration->z(), 9.81, 0.05);
  EXPECT_NEAR(p.acceleration->head<2>().norm(), 0, 0.05);
  ASSERT_TRUE(p.gyroDegPerSec);
  EXPECT_LT(p.gyroDegPerSec->norm(), 1.0);
  ASSERT_EQ(p.forces.size(), 2u);
  double total = 0;
  for (const protocol::ForceResistance& f : p.forces) {
    EXPECT_TRUE(f.name == "lf" || f.name == "rf");
    EXPECT_NEAR(f.center.z(), -0.01, 0.002) << f.name;  // on the sole
    EXPECT_LT(std::abs(f.center.x()), 0.04);
    EXPECT_LT(std::abs(f.center.y()), 0.08);
    EXPECT_GT(f.force.z(), 15) << f.name;
    total += f.force.z();
  }
  EXPECT_NEAR(total, 4.6071 * 9.81, 1.0);
  for (std::size_t i = 0; i < robot::kHingeCount; ++i) {
    ASSERT_TRUE(p.jointAnglesDeg[i]);
    EXPECT_NEAR(*p.jointAnglesDeg[i], 0, 1.0);
  }
  EXPECT_FALSE(p.jointAnglesDeg[robot::index(JointId::kLLeg7)]);
}

// The referee places robots between the step and the perception (fouls, kick-off clearing): the FRP point
// must stay on the foot, not be reported where the foot was before the move (was 11-12 m off).
TEST(Simulation, FootPressureStaysOnTheFootWhenTheRobotIsMovedAfterTheStep) {
  Simulation sim(quiet());
  const AgentId a = standingAgent(sim);
  for (int i = 0; i < 100; ++i) {
    holdZero(sim, a);
    sim.step();
  }
  const protocol::Perception before = sim.perceive(a);
  holdZero(sim, a);
  sim.step();
  sim.place(a, {4.0, -11.5, 0.385}, 90);
  const protocol::Perception p = sim.perceive(a);
  ASSERT_EQ(p.forces.size(), 2u);
  ASSERT_EQ(before.forces.size(), 2u);
  for (std::size_t f = 0; f < 2; ++f) {
    EXPECT_LT(p.forces[f].center.norm(), 0.12) << p.forces[f].name << " " << p.forces[f].center.transpose();
    EXPECT_NEAR((p.forces[f].center - before.forces[f].center).norm(), 0, 0.01) << p.forces[f].name;
    EXPECT_NEAR((p.forces[f].force - before.forces[f].force).norm(), 0, 1.0) << p.forces[f].name;
  }
}

TEST(Simulation, GameStateCarriesIdentityOnceAfterInit) {
  Simulation sim(quiet());
  const AgentId a = sim.addAgent(0);
  protocol::Perception p = sim.perceive(a);
  ASSERT_TRUE(p.gameState);
  EXPECT_FALSE(p.gameState->unum);
  EXPECT_EQ(p.gameState->playModeName, "BeforeKickOff");
  sim.setTeam(a, 7, protocol::Side::kRight, "B");
  p = sim.perceive(a);
  EXPECT_EQ(p.gameState->unum, 7);
  EXPECT_EQ(p.gameState->side, protocol::Side::kRight);
  p = sim.perceive(a);
  EXPECT_FALSE(p.gameState->unum);
  EXPECT_EQ(p.gameState->scoreLeft, 0);
  // Game time stands still before the kick-off and runs after it.
  sim.step();
  EXPECT_EQ(sim.game().gameTime, 0);
  sim.game().playMode = protocol::PlayMode::kPlayOn;
  sim.step();
  EXPECT_NEAR(sim.game().gameTime, 0.02, 1e-12);
}

TEST(Simulation, BeamMirrorsClampsAndObeysThePlayMode) {
  Simulation sim(quiet());
  const AgentId left = sim.addAgent(0);
  const AgentId right = sim.addAgent(0);
  EXPECT_FALSE(sim.beam(left, -1, 0, 0));  // no team yet
  sim.setTeam(left, 1, protocol::Side::kLeft, "A");
  sim.setTeam(right, 1, protocol::Side::kRight, "B");
  ASSERT_TRUE(sim.beam(left, -5, 2, 0));
  ASSERT_TRUE(sim.beam(right, -5, 2, 0));
  const AgentTruth l = sim.truth(left), r = sim.truth(right);
  EXPECT_TRUE(l.torsoPosition.isApprox(Eigen::Vector3d(-5, 2, 0.4)));
  EXPECT_TRUE(r.torsoPosition.isApprox(Eigen::Vector3d(5, -2, 0.4)));
  // Rotation 0 faces the opponent goal: the robot's forward (+y local) is +x for left, -x for right.
  EXPECT_TRUE((l.torsoOrientation * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_TRUE((r.torsoOrientation * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitX(), 1e-9));
  // Clamps: own half only, inside the touch lines.
  ASSERT_TRUE(sim.beam(left, 4, -30, 90));
  EXPECT_TRUE(sim.truth(left).torsoPosition.isApprox(Eigen::Vector3d(0, -10, 0.4)));
  ASSERT_TRUE(sim.beam(left, -40, 0, 0));
  EXPECT_NEAR(sim.truth(left).torsoPosition.x(), -15, 1e-12);
  EXPECT_FALSE(sim.beam(left, std::nan(""), 0, 0));
  sim.game().playMode = protocol::PlayMode::kPlayOn;
  EXPECT_FALSE(sim.beam(left, -1, 1, 0));
  EXPECT_NEAR(sim.truth(left).torsoPosition.x(), -15, 1e-12);
  sim.game().playMode = protocol::PlayMode::kGoalRight;
  EXPECT_TRUE(sim.beam(left, -1, 1, 0));
}

TEST(Simulation, BeamNoiseIsBoundedAndSeeded) {
  auto beamed = [](std::uint64_t seed) {
    SimConfig c;
    c.seed = seed;
    Simulation sim(c);
    const AgentId a = sim.addAgent(0);
    sim.setTeam(a, 1, protocol::Side::kLeft, "A");
    sim.beam(a, -5, 0, 0);
    return sim.truth(a);
  };
  const AgentTruth a = beamed(11), b = beamed(11), c = beamed(12);
  EXPECT_EQ(a.torsoPosition, b.torsoPosition);
  EXPECT_NE(a.torsoPosition, c.torsoPosition);
  for (const AgentTruth& t : {a, c}) {
    EXPECT_LE(std::abs(t.torsoPosition.x() + 5), 0.05);
    EXPECT_LE(std::abs(t.torsoPosition.y()), 0.05);
    const Eigen::Vector3d forward = t.torsoOrientation * Eigen::Vector3d::UnitY();
    EXPECT_LE(std::abs(std::atan2(forward.y(), forward.x())), robot::degToRad(10) + 1e-9);
  }
}

TEST(Simulation, JointSpeedIsClampedToTheMaximum) {
  Simulation sim(quiet());
  const AgentId a = standingAgent(sim);
  sim.setJointVelocity(a, JointId::kHead1, 100);
  sim.setJointVelocity(a, JointId::kLArm2, std::nan(""));  // ignored
  sim.step();
  const double moved = sim.jointAngles(a)[robot::index(JointId::kHead1)];
  EXPECT_GT(moved, 0.1);
  EXPECT_LE(moved, robot::kDefaultMaxSpeed * 0.02 + 1e-3);
  // Kept until changed: the head keeps turning until its stop at 120 degrees.
  for (int i = 0; i < 40; ++i)
    sim.step();
  EXPECT_NEAR(robot::radToDeg(sim.jointAngles(a)[robot::index(JointId::kHead1)]), 120, 1.0);
}

TEST(Simulation, RobotsSpawnApartOffThePitch) {
  Simulation sim(quiet());
  std::vector<AgentId> ids;
  for (int i = 0; i < 22; ++i)
    ids.push_back(sim.addAgent(i % 5));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Eigen::Vector3d p = sim.truth(ids[i]).torsoPosition;
    EXPECT_LT(p.y(), -10.5);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT((p - sim.truth(ids[j]).torsoPosition).norm(), 1.0);
    }
  }
  EXPECT_EQ(sim.agents().size(), 22u);
  sim.removeAgent(ids[3]);
  EXPECT_FALSE(sim.hasAgent(ids[3]));
  EXPECT_EQ(sim.agents().size(), 21u);
  EXPECT_THROW(sim.truth(ids[3]), std::out_of_range);
  EXPECT_THROW(sim.addAgent(9), std::invalid_argument);
  for (int i = 0; i < 10; ++i)
    sim.step();  // 21 robots standing in their spawn points
}

TEST(Simulation, BallRestsOnTheGroundAndBounces) {
  Simulation sim(quiet());
  EXPECT_TRUE(sim.ballPosition().isApprox(Eigen::Vector3d(0, 0, 0.042)));
  sim.setBall({1, 1, 1.0});
  double lowest = 1, highestAfterBounce = 0;
  bool bounced = false;
  for (int i = 0; i < 100; ++i) {
    sim.step();
    const double z = sim.ballPosition().z();
    if (!bounced && sim.ballVelocity().z() > 0) bounced = true;
    if (!bounced) lowest = std::min(lowest, z);
    if (bounced) highestAfterBounce = std::max(highestAfterBounce, z);
  }
  EXPECT_TRUE(bounced);
  EXPECT_GT(highestAfterBounce, 0.2);  // bounce 0.8 from 1 m
  EXPECT_LT(highestAfterBounce, 1.0);
  for (int i = 0; i < 500; ++i)
    sim.step();
  EXPECT_NEAR(sim.ballPosition().z(), 0.042, 0.003);
  // Rolling: the drag slows it down.
  sim.setBall({0, 0, 0.042}, {2, 0, 0});
  for (int i = 0; i < 50; ++i)
    sim.step();
  EXPECT_LT(sim.ballVelocity().norm(), 2.0);
  EXPECT_GT(sim.ballPosition().x(), 0.5);
}

TEST(Simulation, BallBouncesOffTheGoalPost) {
  Simulation sim(quiet());
  // Straight at the left post of the right goal (15, 1.05 + 0.02), at mid height.
  sim.setBall({13, 1.07, 0.4}, {6, 0, 0});
  for (int i = 0; i < 30; ++i)
    sim.step();
  EXPECT_LT(sim.ballPosition().x(), 15);
  EXPECT_LT(sim.ballVelocity().x(), 0);
}

TEST(Simulation, SameSeedSameInputsGiveBitIdenticalStates) {
  auto run = [](std::uint64_t seed) {
    Simulation sim(SimConfig{.seed = seed});
    const AgentId a = standingAgent(sim);
    const AgentId b = standingAgent(sim, protocol::Side::kRight, -0.5, 0.1);
    sim.setBall({0.3, 0, 0.2}, {0.5, 0.1, 0});
    std::vector<double> state;
    for (int i = 0; i < 200; ++i) {
      sim.setJointVelocity(a, JointId::kLLeg3, std::sin(i * 0.1));
      sim.setJointVelocity(b, JointId::kRArm1, std::cos(i * 0.1));
      sim.step();
      const protocol::Perception p = sim.perceive(a);
      state.push_back(p.acceleration->x());
    }
    for (AgentId id : {a, b}) {
      for (std::size_t i = 0; i < robot::kBodyPartCount; ++i) {
        const Eigen::Isometry3d pose = sim.partPose(id, robot::bodyPartAt(i));
        state.insert(state.end(), pose.matrix().data(), pose.matrix().data() + 16);
      }
    }
    const Eigen::Vector3d ball = sim.ballPosition();
    state.insert(state.end(), ball.data(), ball.data() + 3);
    return state;
  };
  const std::vector<double> first = run(5), second = run(5), other = run(6);
  ASSERT_EQ(first.size(), second.size());
  EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(first.data(), other.data(), first.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace roost::sim
