#pragma once
// A real world::WorldModel fed with synthetic server messages (test/world/synthetic_vision.hpp for the
// polar vision of a known pose), plus a behavior::Context bound the way roost-agent binds it.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "../world/synthetic_vision.hpp"
#include "roost/behavior/context.hpp"
#include "roost/behavior/goal.hpp"
#include "roost/motion/motion_system.hpp"
#include "roost/protocol/perception.hpp"
#include "roost/skills/player_info.hpp"
#include "roost/world/angles.hpp"
#include "roost/world/world_model.hpp"

namespace roost::skills::test {

class SkillWorld {
 public:
  explicit SkillWorld(protocol::Side side = protocol::Side::kLeft, int unum = 7)
      : world(worldConfig()), field_(side), vision_(field_, 5, /*noise=*/false) {
    protocol::Perception p;
    p.time = 0;
    protocol::GameState gs;
    gs.unum = unum;
    gs.side = side;
    gs.playMode = protocol::PlayMode::kBeforeKickOff;
    p.gameState = gs;
    world.update(p);
    context.bind(static_cast<const world::WorldModel&>(world));
    context.bind(request);
    context.bind(static_cast<const PlayerInfo&>(player));
  }

  // The true pose (own frame), ball (own frame, on the ground) and play mode of the following cycles.
  void place(const Eigen::Vector2d& position, double headingDeg) {
    cam.pose = {position, world::degToRad(headingDeg)};
  }
  void setBall(std::optional<Eigen::Vector2d> b) { ball = b; }

  // n cycles standing upright, with a See every third cycle.
  void stand(int n) {
    for (int i = 0; i < n; ++i)
      cycle(Eigen::Quaterniond::Identity());
  }
  // Tips over about the torso's x axis within 0.5 s and lies for a second: +1 onto the back, -1 onto the
  // front (world/fall_detector.cpp: face down, up is -y in the torso frame).
  void fall(int direction) {
    for (int i = 1; i <= 25; ++i)
      cycle(Eigen::Quaterniond(
          Eigen::AngleAxisd(direction * world::kPi / 2 * i / 25, Eigen::Vector3d::UnitX())));
    for (int i = 0; i < 50; ++i)
      cycle(tilt_);
  }
  // Back to upright within a second, then a few upright cycles.
  void rise() {
    const Eigen::Quaterniond from = tilt_;
    for (int i = 1; i <= 50; ++i)
      cycle(from.slerp(i / 50.0, Eigen::Quaterniond::Identity()));
    stand(10);
  }

  // A fresh request as the agent makes one before each tick, and the context's time.
  motion::MotionRequest& resetRequest() {
    request = motion::MotionRequest{};
    context.time = world.time();
    return request;
  }

  static constexpr const char* kTeam = "Roost";
  static world::WorldModelConfig worldConfig() {
    world::WorldModelConfig c;
    c.teamName = kTeam;
    return c;
  }

  world::WorldModel world;
  motion::MotionRequest request;
  // Other robots in view (team kTeam: teammates), own frame.
  std::vector<world::test::TruePlayer> others;
  PlayerInfo player;
  behavior::Context context;
  world::test::TrueCamera cam;
  std::optional<Eigen::Vector2d> ball;
  protocol::PlayMode mode = protocol::PlayMode::kPlayOn;

 private:
  void cycle(const Eigen::Quaterniond& q) {
    ++cycles_;
    const double t = cycles_ * 0.02;
    const Eigen::AngleAxisd d(tilt_.conjugate() * q);
    tilt_ = q;
    cam.tilt = q.toRotationMatrix();
    protocol::Perception p;
    p.time = t;
    protocol::GameState gs;
    gs.gameTime = t;
    gs.playMode = mode;
    p.gameState = gs;
    p.gyroDegPerSec = world::radToDeg(1.0) * d.axis() * d.angle() / 0.02;
    p.acceleration = q.conjugate() * Eigen::Vector3d(0, 0, 9.81);
    p.jointAnglesDeg[robot::index(robot::JointId::kHead1)] = world::radToDeg(cam.headYaw);
    p.jointAnglesDeg[robot::index(robot::JointId::kHead2)] = world::radToDeg(cam.headPitch);
    for (std::size_t i = 2; i < robot::kHingeCount; ++i)
      p.jointAnglesDeg[i] = 0.0;
    p.forces.push_back({"lf", {0, 0, 0}, {0, 0, 22}});
    p.forces.push_back({"rf", {0, 0, 0}, {0, 0, 23}});
    if (cycles_ % 3 == 0) {
      std::optional<Eigen::Vector3d> b;
      if (ball) b = Eigen::Vector3d(ball->x(), ball->y(), field_.dims().ballRadius);
      p.vision = vision_.see(cam, b, others);
    }
    world.update(p);
  }

  world::Field field_;
  world::test::SyntheticVision vision_;
  Eigen::Quaterniond tilt_ = Eigen::Quaterniond::Identity();
  int cycles_ = 0;
};

// A goal with named arguments that outlives its use.
struct GoalArgs {
  std::vector<behavior::GoalArg> args;
  behavior::Goal goal() const { return {"", args}; }
};

}  // namespace roost::skills::test
