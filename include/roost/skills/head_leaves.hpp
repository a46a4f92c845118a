#pragma once
// Leaves that aim the head (MotionRequest::head): track the ball, or look around.

#include "roost/behavior/leaf.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/world/head_control.hpp"

namespace roost::skills {

// track_ball: with `active` set, world::HeadControl's decision (track the ball, glance at landmarks when
// the pose gets uncertain, look at the estimate, scan); otherwise straight at the ball filter's estimate.
// Capability: 1 when the ball was seen just now, falling linearly to 0 at `lost_age` s; 0 when never seen.
class TrackBall : public behavior::Leaf {
 public:
  bool active = true;
  double lostAge = 3;

  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

 private:
  world::HeadControl head_;
};

// look_around: a triangle sweep of the head yaw over +-amplitude_deg every `period` s, the pitch
// alternating between pitch_near_deg and pitch_far_deg each half sweep. Capability: rises from 0.2 to 1 as
// the ball's last sighting ages to lost_age s (1 when never seen): the less we know, the more worth it.
class LookAround : public behavior::Leaf {
 public:
  double amplitudeDeg = 110;
  double period = 3;
  double pitchNearDeg = -35, pitchFarDeg = -15;
  double lostAge = 3;

  void onEnter(behavior::Context& c) override;
  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

 private:
  double start_ = 0;
};

void registerHeadLeaves(behavior::Registry& registry);

}  // namespace roost::skills
