#include "roost/world/world_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "roost/protocol/perception_codec.hpp"
#include "roost/world/angles.hpp"
#include "synthetic_vision.hpp"

namespace roost::world {
namespace {

using protocol::Landmark;
using protocol::Perception;

Perception firstPerception(int unum, protocol::Side side) {
  Perception p;
  p.time = 0;
  protocol::GameState gs;
  gs.unum = unum;
  gs.side = side;
  gs.playMode = protocol::PlayMode::kBeforeKickOff;
  p.gameState = gs;
  return p;
}

class WorldModelOnASide : public ::testing::TestWithParam<protocol::Side> {};

TEST_P(WorldModelOnASide, LocalizesAndTracksBallAndPlayersFromSynthesisedPerceptions) {
  const protocol::Side side = GetParam();
  const Field field(side);
  test::SyntheticVision vision(field, 21);
  WorldModelConfig config;
  config.teamName = "Roost";
  WorldModel world(config);
  world.update(firstPerception(4, side));
  EXPECT_EQ(world.unum(), 4);
  EXPECT_EQ(world.side(), side);

  test::TrueCamera cam{{{-7, 2}, degToRad(-20)}};
  const Eigen::Vector3d ball(-5.5, 1.2, 0.042);
  const std::vector<test::TruePlayer> players{{"Roost", 9, {-4, -1}}, {"Other", 2, {-3, 3}, 0.1}};
  for (int cycle = 1; cycle <= 250; ++cycle) {
    const double t = cycle * 0.02;
    cam.headYaw = degToRad(90) * std::sin(t * 1.5);
    cam.headPitch = degToRad(-25);
    std::optional<protocol::Vision> v;
    if (cycle % 3 == 0) v = vision.see(cam, ball, players);
    const UpdateReport& report = world.update(test::standingPerception(t, cam, v));
    EXPECT_TRUE(report.rejected.empty()) << report.rejected.front();
  }
  ASSERT_TRUE(world.self().initialized());
  EXPECT_LT((world.pose().position - cam.pose.position).norm(), 0.05);
  EXPECT_LT(std::abs(normalizeAngle(world.pose().heading - cam.pose.heading)), degToRad(1));
  ASSERT_TRUE(world.ball().known());
  EXPECT_LT((world.ball().position() - ball.head<2>()).norm(), 0.05);
  EXPECT_LT(world.ball().velocity().norm(), 0.1);
  const auto* mate = world.players().find(true, 9);
  const auto* opponent = world.players().find(false, 2);
  ASSERT_NE(mate, nullptr);
  ASSERT_NE(opponent, nullptr);
  EXPECT_LT((mate->position - Eigen::Vector2d(-4, -1)).norm(), 0.1);
  EXPECT_FALSE(mate->fallen);
  EXPECT_LT((opponent->position - Eigen::Vector2d(-3, 3)).norm(), 0.1);
  EXPECT_TRUE(opponent->fallen);  // its head is 0.1 m above the ground
  EXPECT_FALSE(world.fallen());
  EXPECT_TRUE(world.body().leftFoot().touching);
  ASSERT_TRUE(world.naive().estimate());

  // Without vision the players age out; the ball stays, ever less certain.
  const double ballSigma = world.ball().positionCovariance().trace();
  cam.headYaw = 0;
  for (int cycle = 251; cycle <= 450; ++cycle)
    world.update(test::standingPerception(cycle * 0.02, cam, std::nullopt));
  EXPECT_EQ(world.players().find(true, 9), nullptr);
  EXPECT_EQ(world.players().find(false, 2), nullptr);
  EXPECT_GT(world.ball().positionCovariance().trace(), ballSigma);
}

INSTANTIATE_TEST_SUITE_P(BothSides, WorldModelOnASide,
                         ::testing::Values(protocol::Side::kLeft, protocol::Side::kRight));

// The torso sways as in walking; the world model must estimate the tilt from the gyro and accelerometer
// (with noise) and still localize, since the camera pose depends on it.
TEST(WorldModel, LocalizesWhileTheTorsoSways) {
  const Field field;
  test::SyntheticVision vision(field, 31);
  WorldModel world;
  world.update(firstPerception(6, protocol::Side::kLeft));
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0, 0.5);
  test::TrueCamera cam{{{-8, -2}, degToRad(15)}};
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  std::vector<double> errors, headingErrors;
  for (int cycle = 1; cycle <= 750; ++cycle) {
    const double t = cycle * 0.02;
    const double roll = degToRad(5) * std::sin(2 * kPi * 1.8 * t);
    const double pitch = degToRad(3) + degToRad(3) * std::sin(2 * kPi * 3.6 * t);
    const Eigen::Quaterniond q = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY());
    const Eigen::AngleAxisd step(previous.conjugate() * q);
    previous = q;
    cam.tilt = q.toRotationMatrix();
    cam.headYaw = degToRad(90) * std::sin(t * 1.2);
    cam.headPitch = degToRad(-20);
    std::optional<protocol::Vision> v;
    if (cycle % 3 == 0) v = vision.see(cam, Eigen::Vector3d(-6, -1, 0.042));
    Perception p = test::standingPerception(t, cam, v);
    p.gyroDegPerSec = radToDeg(1.0) * step.axis() * step.angle() / 0.02;
    p.acceleration =
        q.conjugate() * Eigen::Vector3d(0, 0, 9.81) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    world.update(p);
    if (cycle > 150 && cycle % 3 == 0) {
      errors.push_back((world.pose().position - cam.pose.position).norm());
      headingErrors.push_back(std::abs(normalizeAngle(world.pose().heading - cam.pose.heading)));
    }
  }
  std::sort(errors.begin(), errors.end());
  std::sort(headingErrors.begin(), headingErrors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.10);
  EXPECT_LT(errors[errors.size() * 95 / 100], 0.30);
  EXPECT_LT(radToDeg(headingErrors[headingErrors.size() / 2]), 3.0);
  std::printf("swaying torso: position median %.3f m, p95 %.3f m, heading median %.2f deg\n",
              errors[errors.size() / 2], errors[errors.size() * 95 / 100],
              radToDeg(headingErrors[headingErrors.size() / 2]));
  EXPECT_LT((world.ball().position() - Eigen::Vector2d(-6, -1)).norm(), 0.15);
}

// A fall with a pose change nobody reports (the robot slid and turned while down): fall detected by the
// model, the estimate converges again within a few seconds after getting up.
TEST(WorldModel, ConvergesAgainAfterAFallWhileStillLying) {
  const Field field;
  test::SyntheticVision vision(field, 77);
  WorldModel world;
  world.update(firstPerception(5, protocol::Side::kLeft));
  test::TrueCamera cam{{{-4, 3}, degToRad(-30)}};
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  int cycle = 0;
  auto step = [&](const Eigen::Quaterniond& q) {
    ++cycle;
    const double t = cycle * 0.02;
    const Eigen::AngleAxisd d(previous.conjugate() * q);
    previous = q;
    cam.tilt = q.toRotationMatrix();
    cam.headYaw = degToRad(100) * std::sin(t * 1.4);
    std::optional<protocol::Vision> v;
    if (cycle % 3 == 0) v = vision.see(cam);
    Perception p = test::standingPerception(t, cam, v);
    // The truth here keeps the torso where it is while the body turns, so the feet must not be anchored
    // (FallOdometry would move the torso about the soles): they leave the ground once the torso leans.
    if (q.angularDistance(Eigen::Quaterniond::Identity()) > 0.2) p.forces.clear();
    p.gyroDegPerSec = radToDeg(1.0) * d.axis() * d.angle() / 0.02;
    p.acceleration = q.conjugate() * Eigen::Vector3d(0, 0, 9.81);
    world.update(p);
  };
  for (int i = 0; i < 150; ++i)
    step(Eigen::Quaterniond::Identity());
  ASSERT_LT((world.pose().position - cam.pose.position).norm(), 0.05);

  // Falls backwards within 0.5 s, lies for a second, meanwhile slides 0.4 m and turns 50 deg unseen.
  bool detected = false;
  for (int i = 1; i <= 25; ++i)
    step(Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2 * i / 25, Eigen::Vector3d::UnitX())));
  for (int i = 0; i < 50; ++i) {
    step(previous);
    detected |= world.fallen();
  }
  EXPECT_TRUE(detected);
  EXPECT_EQ(world.body().fall().direction(), FallDirection::kBack);
  cam.pose.position += Eigen::Vector2d(0.3, -0.25);
  cam.pose.heading = normalizeAngle(cam.pose.heading + degToRad(50));
  EXPECT_GT((world.pose().position - cam.pose.position).norm(), 0.3);  // the estimate is wrong now
  auto close = [&](double metres, double degrees) {
    return (world.pose().position - cam.pose.position).norm() < metres &&
           std::abs(normalizeAngle(world.pose().heading - cam.pose.heading)) < degToRad(degrees);
  };
  // Still lying: the camera pose comes from the gyro-tracked torso and the head joints, so vision corrects
  // the estimate before the robot is up (with wider measurement noise).
  int recovered = -1;
  for (int i = 0; i < 100 && recovered < 0; ++i) {
    step(previous);
    if (close(0.1, 3)) recovered = i;
  }
  EXPECT_TRUE(world.fallen());
  ASSERT_GE(recovered, 0) << "no convergence within 2 s of lying";
  std::printf("converged %.2f s after the slide, lying\n", recovered * 0.02);
  // Standing up takes a second; the estimate stays with the truth meanwhile.
  for (int i = 0; i < 100; ++i) {
    const double up = std::min(1.0, (i + 1) / 50.0);
    step(Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2 * (1 - up), Eigen::Vector3d::UnitX())));
    EXPECT_TRUE(close(0.2, 10)) << "cycle " << i << " of getting up";
  }
  EXPECT_FALSE(world.fallen());
  EXPECT_TRUE(close(0.05, 2));
}

TEST(WorldModel, BeamResetsThePose) {
  WorldModel world;
  world.update(firstPerception(1, protocol::Side::kLeft));
  EXPECT_FALSE(world.self().initialized());
  world.notifyBeam(-3, 2, 90);
  EXPECT_TRUE(world.self().initialized());
  EXPECT_NEAR(world.pose().position.x(), -3, 1e-12);
  EXPECT_NEAR(world.pose().heading, kPi / 2, 1e-12);
  EXPECT_LT(world.self().covariance()(0, 0), 0.01);
  world.notifyBeam(5, -20, 0);  // the server clamps to its beam area
  EXPECT_NEAR(world.pose().position.x(), 0, 1e-12);
  EXPECT_NEAR(world.pose().position.y(), -10, 1e-12);
}

// The server puts a beamed robot upright: a robot beamed while lying is not believed fallen afterwards (the
// tree's get-up would otherwise start a get-up script on the standing robot).
TEST(WorldModel, ABeamPutsTheRobotUpright) {
  WorldModel world;
  Perception p = firstPerception(1, protocol::Side::kLeft);
  p.gyroDegPerSec = Eigen::Vector3d::Zero();
  p.acceleration = Eigen::Vector3d(0, 9.81, 0);  // on the back
  for (int i = 0; i < 100; ++i) {
    p.time = 0.02 * i;
    world.update(p);
  }
  ASSERT_TRUE(world.fallen());
  world.notifyBeam(-3, 0, 0);
  EXPECT_FALSE(world.fallen());
  p.acceleration = Eigen::Vector3d(0, 0, 9.81);
  for (int i = 100; i < 150; ++i) {
    p.time = 0.02 * i;
    world.update(p);
    EXPECT_FALSE(world.fallen()) << i;
  }
  EXPECT_LT(world.body().fall().tiltDeg(), 5);
}

TEST(WorldModel, OdometryMovesTheEstimateBetweenSees) {
  WorldModel world;
  world.update(firstPerception(1, protocol::Side::kLeft));
  world.notifyBeam(-5, 0, 0);
  test::TrueCamera cam;
  for (int i = 1; i <= 10; ++i) {
    Odometry o;
    o.delta << 0.01, 0, 0;
    world.addOdometry(o);
    world.update(test::standingPerception(i * 0.02, cam, std::nullopt));
  }
  EXPECT_NEAR(world.pose().position.x(), -4.9, 1e-9);
}

// A model given a message with bad values must end up exactly where a model given the same message
// without them does.
TEST(WorldModel, RejectsBadValuesWithoutTouchingTheFilters) {
  const Field field;
  test::SyntheticVision vision(field, 4, false);
  WorldModelConfig config;
  config.teamName = "Roost";
  WorldModel clean(config), dirty(config);
  clean.update(firstPerception(2, protocol::Side::kLeft));
  dirty.update(firstPerception(2, protocol::Side::kLeft));
  test::TrueCamera cam{{{-2, -3}, degToRad(45)}};

  std::size_t rejections = 0;
  bool sawLandmark = false, sawJoint = false, sawNan = false;
  for (int cycle = 1; cycle <= 60; ++cycle) {
    const double t = cycle * 0.02;
    cam.headYaw = degToRad(40) * std::sin(t * 2);
    std::optional<protocol::Vision> v;
    if (cycle % 3 == 0) v = vision.see(cam, Eigen::Vector3d(0, 0, 0.042));
    Perception good = test::standingPerception(t, cam, v);
    Perception bad = good;
    // Values the good message lacks, broken in the bad one.
    good.gyroDegPerSec.reset();
    bad.gyroDegPerSec = Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0);
    good.jointAnglesDeg[robot::index(robot::JointId::kLArm1)].reset();
    bad.jointAnglesDeg[robot::index(robot::JointId::kLArm1)] = 1e6;
    bad.acceleration = Eigen::Vector3d(0, 0, 1e9);
    good.acceleration.reset();
    bad.forces.push_back({"lf", {std::numeric_limits<double>::infinity(), 0, 0}, {0, 0, 10}});
    if (bad.vision) {
      bad.vision->landmarks.push_back({Landmark::kF2L, {-5, 10, 0}});  // a landmark at -5 m
      bad.vision->lines.push_back({{3, 0, -20}, {std::numeric_limits<double>::quiet_NaN(), 0, 0}});
      bad.vision->players.push_back({"Roost", 77, {{protocol::PlayerPart::kHead, {2, 0, 0}}}});
      if (good.vision->ball) {
        bad.vision->ball->distance = -1;
        good.vision->ball.reset();
      }
    }
    protocol::HeardMessage noise;
    noise.team = "Roost";
    noise.message = "garbage";
    bad.heard.push_back(noise);
    clean.update(good);
    const UpdateReport& report = dirty.update(bad);
    rejections += report.rejected.size();
    for (const auto& line : report.rejected) {
      sawLandmark |= line.find("See F2L") != std::string::npos && line.find("-5") != std::string::npos;
      sawJoint |= line.find("HJ laj1") != std::string::npos;
      sawNan |= line.find("GYR torso") != std::string::npos;
    }
  }
  EXPECT_TRUE(sawLandmark);
  EXPECT_TRUE(sawJoint);
  EXPECT_TRUE(sawNan);
  EXPECT_GE(rejections, 60u * 5);
  EXPECT_TRUE(clean.self().initialized());
  EXPECT_EQ(clean.pose().position, dirty.pose().position);
  EXPECT_EQ(clean.pose().heading, dirty.pose().heading);
  EXPECT_EQ(clean.self().covariance(), dirty.self().covariance());
  EXPECT_EQ(clean.ball().state(), dirty.ball().state());
  EXPECT_EQ(clean.body().orientation().orientation().coeffs(),
            dirty.body().orientation().orientation().coeffs());
  EXPECT_EQ(clean.body().joint(robot::JointId::kLArm1), dirty.body().joint(robot::JointId::kLArm1));
  EXPECT_EQ(dirty.players().find(true, 77), nullptr);
}

TEST(WorldModel, RejectsTimeGoingBackwards) {
  WorldModel world;
  Perception p;
  p.time = 10;
  world.update(p);
  p.time = 9;
  const auto& report = world.update(p);
  ASSERT_EQ(report.rejected.size(), 1u);
  EXPECT_NE(report.rejected[0].find("time"), std::string::npos);
  EXPECT_GT(world.time(), 10);
  p.time = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(world.update(p).rejected.size(), 1u);
}

TEST(WorldModel, SayAndHearShareTheBall) {
  const Field field;
  test::SyntheticVision vision(field, 13);
  WorldModelConfig config;
  config.teamName = "Roost";
  WorldModel speaker(config), listener(config);
  speaker.update(firstPerception(3, protocol::Side::kLeft));
  listener.update(firstPerception(8, protocol::Side::kLeft));
  test::TrueCamera speakerCam{{{-1, 0}, 0}}, listenerCam{{{-8, -5}, kPi}};
  const Eigen::Vector3d ball(1.5, 0.5, 0.042);
  for (int cycle = 1; cycle <= 150; ++cycle) {
    const double t = cycle * 0.02;
    speakerCam.headYaw = listenerCam.headYaw = degToRad(80) * std::sin(t * 2);
    std::optional<protocol::Vision> sv, lv;
    if (cycle % 3 == 0) {
      sv = vision.see(speakerCam, ball);
      lv = vision.see(listenerCam);  // facing away: never sees the ball
    }
    speaker.update(test::standingPerception(t, speakerCam, sv));
    Perception lp = test::standingPerception(t, listenerCam, lv);
    if (cycle % 10 == 0) {
      protocol::HeardMessage h;
      h.team = "Roost";
      h.time = t;
      h.directionDeg = 12;
      h.message = speaker.sayMessage();
      lp.heard.push_back(h);
    }
    const auto& report = listener.update(lp);
    EXPECT_TRUE(report.rejected.empty()) << report.rejected.front();
  }
  EXPECT_FALSE(listener.ballLastSeen());
  ASSERT_TRUE(listener.ball().known());
  EXPECT_LT((listener.ball().position() - ball.head<2>()).norm(), 0.1);
  const auto* mate = listener.players().find(true, 3);
  ASSERT_NE(mate, nullptr);
  EXPECT_FALSE(mate->fromVision);
  EXPECT_LT((mate->position - speakerCam.pose.position).norm(), 0.05);
  // The speaker does not take its own message, nor the other team's.
  protocol::HeardMessage own;
  own.team = "Roost";
  own.self = true;
  own.message = speaker.sayMessage();
  Perception p = test::standingPerception(3.02, speakerCam, std::nullopt);
  p.heard.push_back(own);
  EXPECT_TRUE(speaker.update(p).rejected.empty());
}

TEST(WorldModel, LearnsTheTeamNameFromItsOwnSay) {
  WorldModel world;
  Perception p;
  p.time = 1;
  protocol::HeardMessage h;
  h.team = "UTA";
  h.self = true;
  h.message = "x";
  p.heard.push_back(h);
  world.update(p);
  EXPECT_EQ(world.teamName(), "UTA");
}

TEST(WorldModel, ReadsEveryRecordedServerMessage) {
  std::ifstream in(std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/server_to_agent.txt");
  ASSERT_TRUE(in);
  std::string line;
  int n = 0, withVision = 0;
  protocol::PerceptionParser parser;
  while (std::getline(in, line)) {
    ++n;
    Perception p;
    ASSERT_TRUE(parser.parse(line, p)) << "line " << n;
    WorldModelConfig config;
    config.teamName = "UTA";
    WorldModel world(config);
    const auto& report = world.update(p);
    for (const auto& r : report.rejected) {
      // The recorded team talks in its own format, which is not ours to decode.
      EXPECT_EQ(r.rfind("hear UTA", 0), 0u) << "line " << n << ": " << r;
    }
    if (report.vision) ++withVision;
  }
  EXPECT_EQ(n, 60);
  EXPECT_GT(withVision, 20);
}

}  // namespace
}  // namespace roost::world

namespace roost::world {
namespace {

// Random messages mixing plausible values with NaN, infinities, huge and negative numbers: the model never
// crashes and its filters stay finite.
TEST(WorldModel, SurvivesRandomGarbage) {
  std::mt19937 rng(99);
  const double nasty[] = {std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity(),
                          1e308,
                          -1e308,
                          -5,
                          0,
                          1e6,
                          -0.0};
  std::uniform_real_distribution<double> u(-30, 30);
  std::uniform_int_distribution<int> pick(0, 12), coin(0, 1);
  auto value = [&] { return pick(rng) < 9 && coin(rng) ? nasty[pick(rng) % 9] : u(rng); };
  auto polar = [&] { return protocol::Polar{std::abs(value()), value() * 2, value()}; };
  WorldModelConfig config;
  config.teamName = "Roost";
  WorldModel world(config);
  world.update(firstPerception(1, protocol::Side::kLeft));
  world.notifyBeam(-3, 0, 0);
  double t = 0;
  for (int i = 0; i < 3000; ++i) {
    Perception p;
    t += coin(rng) ? 0.02 : value();
    p.time = t;
    if (coin(rng)) p.gyroDegPerSec = Eigen::Vector3d(value(), value(), value());
    if (coin(rng)) p.acceleration = Eigen::Vector3d(value(), value(), value() + 9.81);
    for (std::size_t j = 0; j < robot::kHingeCount; ++j) {
      if (coin(rng)) p.jointAnglesDeg[j] = value();
    }
    if (coin(rng))
      p.forces.push_back({coin(rng) ? "lf" : "rf", {value(), value(), value()}, {value(), value(), value()}});
    if (coin(rng)) {
      protocol::Vision v;
      for (int k = 0; k < pick(rng) % 5; ++k)
        v.landmarks.push_back({static_cast<Landmark>(pick(rng) % 8), polar()});
      if (coin(rng)) v.ball = polar();
      for (int k = 0; k < pick(rng) % 4; ++k)
        v.lines.push_back({polar(), polar()});
      for (int k = 0; k < pick(rng) % 3; ++k) {
        v.players.push_back(
            {coin(rng) ? "Roost" : "Other", pick(rng) - 1, {{protocol::PlayerPart::kHead, polar()}}});
      }
      p.vision = v;
    }
    if (coin(rng)) {
      TeamMessage m;
      m.unum = 1 + pick(rng) % 11;
      m.pose = {{value(), value()}, value()};
      m.poseSigma = value();
      m.ball = TeamMessage::Ball{{value(), value()}, {value(), value()}, value(), value()};
      protocol::HeardMessage h;
      h.team = "Roost";
      h.time = t;
      h.message = coin(rng) ? encodeTeamMessage(m) : "x(y)z";
      p.heard.push_back(h);
    }
    world.update(p);
    ASSERT_TRUE(world.pose().position.allFinite()) << "message " << i;
    ASSERT_TRUE(std::isfinite(world.pose().heading)) << "message " << i;
    ASSERT_TRUE(world.self().covariance().allFinite()) << "message " << i;
    ASSERT_TRUE(world.ball().state().allFinite()) << "message " << i;
    ASSERT_TRUE(world.ball().covariance().allFinite()) << "message " << i;
    ASSERT_TRUE(world.body().orientation().orientation().coeffs().allFinite()) << "message " << i;
    for (const auto& pl : world.players().players())
      ASSERT_TRUE(pl.position.allFinite());
    ASSERT_EQ(world.sayMessage().size(), kTeamMessageLength);
  }
}

}  // namespace
}  // namespace roost::world

namespace roost::world {
namespace {

// The first recorded message (rcssserver3d, before the beam): F1L at (18.68 m, 53.85 deg) and F1R at
// (18.68 m, -53.73 deg). Equal distances put the robot on x = 0 at y = 10 - sqrt(18.68^2 - 15^2) = -1.13 (the
// head is 0.54 m up and the flags 5 deg below it, which changes the ground distance by < 0.1 m); F1R
// then lies at atan2(11.13, 15) = 36.6 deg, seen 53.7 deg to the right: heading about 90 deg.
TEST(WorldModel, RecordedFlagsGiveTheImpliedPose) {
  std::ifstream in(std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/server_to_agent.txt");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  Perception p;
  ASSERT_TRUE(protocol::parsePerception(line, p).ok());
  WorldModel world;
  world.update(p);
  ASSERT_TRUE(world.self().initialized());
  EXPECT_NEAR(world.pose().position.x(), 0, 0.15);
  EXPECT_NEAR(world.pose().position.y(), -1.13, 0.2);
  EXPECT_NEAR(radToDeg(world.pose().heading), 90, 3);
  ASSERT_TRUE(world.ball().known());  // B at 1.89 m, 58 deg below the horizon
  EXPECT_LT(world.ballRelative().norm(), 1.9);
}

}  // namespace
}  // namespace roost::world
