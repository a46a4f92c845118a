#pragma once
// dribble_shot (session 12): the shot out of the dribble as a stop, fine steps and the standing kick. A kick
// asked for out of the walk fails (the gait's last steps knock the ball on; cutting the gait falls), so
// the leaf first stands until the gait has stopped, then fine-steps until the ball lies in the standing
// kick's window, stands until the robot has settled, and kicks (docs/soccer.md "Session 12: shot").

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "roost/behavior/leaf.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/motion/gait.hpp"
#include "roost/world/world_model.hpp"

namespace roost::skills {

struct DribbleShotParams {
  double stopTime = 1.2;      // s standing first: the gait's stop (bench: idle 0.5-1.2 s after the request)
  double settle = 2.5;        // s standing at the spot before the kick (bench: 2 s after the gait is idle)
  double goalX = 0.165;       // m ahead of the torso: where the fine steps bring the ball
  double goalInside = 0.02;   // m inside the kicking foot's line
  double fineStop = 0.02;     // m: stand within this of the goal ...
  double fineResume = 0.035;  // m: ... and step again only beyond this
  double lost = 0.5;          // m: the ball further than this from the torso ends the shot (Failure)
  double timeout = 8;         // s from the start to the kick: Failure after it
  double maxAge = 1;          // s: the ball must have been seen this recently
};

enum class ShotPhase : std::uint8_t { kStop, kFine, kKick };

struct ShotState {
  ShotPhase phase = ShotPhase::kStop;
  double start = 0;                     // s: the leaf's start
  std::optional<double> standingSince;  // s: the fine steps' stand decision
  double kickStart = 0;                 // s
  bool left = true;                     // the kicking foot (chosen when the kick starts)
};

struct ShotAction {
  enum class Kind : std::uint8_t { kStand, kStep, kKick, kFail, kDone } kind = Kind::kStand;
  motion::WalkRequest walk;  // kStep
  bool left = true;          // kKick
};

// One cycle of the shot: `ball` is the egocentric ball (x forward, y left) when seen within maxAge, else
// nothing; `footY` the robot type's foot offset; `kickDuration` the kick script's length. Updates `s`.
// Stop phase: stand for stopTime. Fine phase: decideFineStep towards the ball at (goalX, +-(footY -
// goalInside)) on the side the ball is on; standing there `settle` s starts the kick with that foot.
// Kick phase: kKick until kickDuration, then kDone. kFail: no ball, the ball beyond `lost`, or `timeout`
// passed before the kick.
ShotAction stepDribbleShot(ShotState& s, const std::optional<Eigen::Vector2d>& ball, double now, double footY,
                           double kickDuration, const DribbleShotParams& p = {});

// Whether a dribble_shot may start: the ball (egocentric, seen recently) in front within [minX, maxX]
// ahead and `width` to either side, the torso's line from the ball into the goal mouth (shotOnGoal), and no
// opponent of `opponents` (own frame) within `clear` m of the ball.
struct ShotEntry {
  double minX = 0.1, maxX = 0.35, width = 0.1;
  double clear = 1.0;
};
bool dribbleShotReady(const Eigen::Vector2d& ballLocal, const world::Pose2& pose, const world::Field& field,
                      const std::vector<Eigen::Vector2d>& opponents, const ShotEntry& e = {});

class DribbleShot : public behavior::Leaf {
 public:
  // DribbleShotParams' fields (the parameters of the same names, docs/skills.md).
  double stopTime = 1.2, settle = 2.5, goalX = 0.165, goalInside = 0.02, lost = 0.5, timeout = 8, maxAge = 1;
  double kickDuration = 2.9;  // s: kick_left.mot's length (the kick leaf's duration)

  void onEnter(behavior::Context& c) override;
  behavior::Capability capability(const behavior::Context& c, const behavior::Goal& g) const override;
  behavior::Status tick(behavior::Context& c, const behavior::Goal& g) override;

  ShotPhase phase() const { return state_.phase; }

 private:
  ShotState state_;
  bool active_ = false;
  double lastTick_ = -1e9;
  std::uint32_t run_ = 0;
};

// Registers the dribble_shot leaf and the predicate dribble_shot_ready (dribbleShotReady with the goal
// args clear, default 1 m; the ball seen within 1 s, not fallen).
void registerDribbleShot(behavior::Registry& registry);

}  // namespace roost::skills
