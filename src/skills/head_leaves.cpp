#include "roost/skills/head_leaves.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "roost/skills/access.hpp"
#include "roost/world/angles.hpp"

namespace roost::skills {

using behavior::Capability;
using behavior::Context;
using behavior::Goal;
using behavior::Num;
using behavior::Status;
using world::degToRad;

namespace {

// hj1 and hj2 limits of the Nao (robot/joints.hpp), as HeadControl uses them.
constexpr double kMaxYawDeg = 119, kMinPitchDeg = -44, kMaxPitchDeg = 44;

void requestHead(Context& c, double yaw, double pitch) {
  yaw = std::clamp(world::normalizeAngle(yaw), -degToRad(kMaxYawDeg), degToRad(kMaxYawDeg));
  pitch = std::clamp(pitch, degToRad(kMinPitchDeg), degToRad(kMaxPitchDeg));
  requestOf(c).head = std::array<double, 2>{yaw, pitch};
}

// 1 for a sighting now, falling linearly to 0 at lostAge; nullopt when the ball was never seen.
std::optional<double> freshness(const world::WorldModel& world, double lostAge) {
  const auto age = ballAge(world);
  if (!age) return std::nullopt;
  return std::clamp(1.0 - *age / std::max(lostAge, 1e-6), 0.0, 1.0);
}

}  // namespace

Capability TrackBall::capability(const Context& c, const Goal&) const {
  const world::WorldModel& world = worldOf(c);
  if (!world.ball().known()) return {0.0, 1.0};
  return {freshness(world, lostAge).value_or(0.0), 1.0};
}

Status TrackBall::tick(Context& c, const Goal&) {
  const world::WorldModel& world = worldOf(c);
  if (active) {
    const world::HeadCommand command = head_.decide(world);
    requestHead(c, command.yaw, command.pitch);
    return Status::Running;
  }
  const auto ball = ballLocal(world);
  if (!ball) return Status::Failure;
  const double cameraHeight =
      world.body().camera().cameraToEgo.translation().z() + world.config().torsoHeight;
  requestHead(c, std::atan2(ball->y(), ball->x()),
              std::atan2(world.field().dims().ballRadius - cameraHeight, std::max(ball->norm(), 0.05)));
  return Status::Running;
}

void LookAround::onEnter(Context& c) {
  start_ = c.time;
}

Capability LookAround::capability(const Context& c, const Goal&) const {
  const auto fresh = freshness(worldOf(c), lostAge);
  return {fresh ? 0.2 + 0.8 * (1.0 - *fresh) : 1.0, 1.0};
}

Status LookAround::tick(Context& c, const Goal&) {
  // Triangle wave starting at the centre, going left first: 0 -> +A -> -A -> 0 over one period.
  const double phase = std::fmod(std::max(c.time - start_, 0.0) / std::max(period, 1e-3), 1.0);
  const double wave = phase < 0.25 ? 4 * phase : phase < 0.75 ? 2 - 4 * phase : 4 * phase - 4;
  const double pitch = phase < 0.5 ? pitchFarDeg : pitchNearDeg;
  requestHead(c, degToRad(amplitudeDeg) * wave, degToRad(pitch));
  return Status::Running;
}

void registerHeadLeaves(behavior::Registry& registry) {
  registry.leaf<TrackBall>("track_ball", "aims the head at the ball (or world::HeadControl's choice)")
      .param(
          "active", &TrackBall::active,
          behavior::Bool().def(true).help("use HeadControl (glances at landmarks when the pose is unsure)"))
      .param("lost_age", &TrackBall::lostAge,
             Num().def(3).range(0.1, 60).unit("s").help("capability reaches 0 at this ball age"));
  registry.leaf<LookAround>("look_around", "sweeps the head left and right")
      .param("amplitude", &LookAround::amplitudeDeg,
             Num().def(110).range(0, kMaxYawDeg).unit("deg").help("yaw sweep half-width"))
      .param("period", &LookAround::period, Num().def(3).range(0.2, 60).unit("s").help("one full sweep"))
      .param("pitch_near", &LookAround::pitchNearDeg,
             Num().def(-35).range(kMinPitchDeg, kMaxPitchDeg).unit("deg").help("second half sweep"))
      .param("pitch_far", &LookAround::pitchFarDeg,
             Num().def(-15).range(kMinPitchDeg, kMaxPitchDeg).unit("deg").help("first half sweep"))
      .param("lost_age", &LookAround::lostAge,
             Num().def(3).range(0.1, 60).unit("s").help("ball age at which the capability reaches 1"));
}

}  // namespace roost::skills
