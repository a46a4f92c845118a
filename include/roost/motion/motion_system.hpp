#pragma once
// The one place that decides, every cycle, which generator owns which joint — a joint-angle script, the
// gait, the head controller or a posture — blends the hand-overs, and turns the targets into joint
// velocities through the JointController.
//
// Rules:
// - A script, once started, runs to its end (unless a request sets `interrupt`); its final targets hold
//   while the request still names it. It starts when a request names another script (or bumps
//   `scriptRun`). While the gait is walking, the gait is stopped first, unless `interrupt` is set.
// - The gait owns the joints its patterns drive while it is not idle; asking for something else stops it
//   (slowing down, then ramping down), and only then does the posture or script take over.
// - The head controller owns hj1/hj2 whenever a request carries head angles and no script drives the head.
// - Every other joint follows the requested posture (`stand` by default).
// - When a joint changes hands (or the posture changes) its target fades from the last one to the new
//   source over `blendTime` (smoothstep); scripts are not faded, their lines carry their own speeds.
// - With autoGetUp, lying on the front or back for 0.3 s starts the matching get-up script at once.
// - When a get-up script ends (started by autoGetUp or requested), the robot settles: it holds the stand
//   posture with the ankles' lean feedback until it is quiet (MotionConfig::settle*); only then does a
//   walk or another script start (the walk with its normal start ramp).
// - A get-up has failed when the torso rose (upright) during it and the robot lies again, when a get-up
//   lies once it is past its script's line marked fail=lying (the back get-ups' push after the rock-up;
//   lying there means more than ~70 deg from vertical for failIfLyingTime, or the fall detector's lying; with
//   failIfFallingBack also a torso falling back from its lowest tilt, from a line before that), or when it
//   ended with the robot still lying: the next get-up starts at once (a failed script is cut). After
//   rollAfterFailedBack failed back get-ups in a row the next one from the back is the roll script, which
//   turns the robot onto its front, where the front get-up takes over (chooseGetUp). Otherwise, after
//   shuffleAfterFailedBack failed back get-ups in a row, the shuffle script first pushes the robot along
//   the ground towards its head, away from a robot at its feet, and the back get-up follows.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "roost/motion/balance.hpp"
#include "roost/motion/fall_detector.hpp"
#include "roost/motion/gait.hpp"
#include "roost/motion/gait_generator.hpp"
#include "roost/motion/joint_controller.hpp"
#include "roost/motion/script_library.hpp"
#include "roost/motion/script_player.hpp"

namespace roost::motion {

struct MotionRequest {
  enum class Kind : std::uint8_t { kPosture, kScript, kWalk };
  Kind kind = Kind::kPosture;
  std::string posture = "stand";  // kPosture; also the posture of joints no generator drives
  std::string script;             // kScript: a name in the ScriptLibrary
  bool mirrored = false;          // kScript: play it with left and right swapped
  std::uint32_t scriptRun = 0;    // kScript: a new value restarts the same script
  bool interrupt = false;         // start the script / posture now, cutting a running script or the gait
  WalkRequest walk;               // kWalk: step in place for a zero request
  std::string gait;               // kWalk: gait name; empty = the configured default
  std::optional<std::array<double, 2>> head;  // hj1 (yaw), hj2 (pitch) targets in rad
  // The caller (the get_up leaf, from the world model) knows a robot or the ball at the lying robot's feet,
  // where getup_back's leg swing lands: autoGetUp's first back get-up is then the shuffle (away from it),
  // also when the back get-up has started and is still at rest before its rock-up
  // (MotionConfig::shuffleFirstIfFeetBlocked; docs/motion.md "Session 11").
  bool feetBlocked = false;
  // The caller's world model has a robot that is not lying at the lying robot's feet, where getup_back's
  // leg swing lands: a back get-up at rest holds its rest while it stays, up to
  // MotionConfig::holdRestWhileRobotAtFeet (docs/motion.md "Session 14").
  bool robotAtFeet = false;
  // The caller's world model has the ball between the lying robot's feet
  // (MotionConfig::rollFirstIfBallAtFeet).
  bool ballAtFeet = false;
  // Roll to the right (the roll script mirrored) instead of to the left: the caller has the ball or robots
  // beside the lying robot's left (in session 14's matches every roll that failed rolled into the ball on
  // the left and the robot going for it).
  bool rollRight = false;
};

struct MotionInput {
  double time = 0;                                          // s, the server's clock
  robot::JointArray angles{};                               // measured, rad
  Eigen::Vector3d gyroDegPerSec = Eigen::Vector3d::Zero();  // GYR, torso frame
  Eigen::Vector3d acc{0, 0, 9.81};                          // ACC, m/s^2, torso frame
};

// Which get-up to play: from the front the front get-up; from the back the back get-up, unless
// `failedBackInARow` back get-ups in a row have failed and that is at least `rollAfter` (>= 0), then the roll
// onto the front, or else at least `shuffleAfter` (>= 0), then the shuffle: the robot pushes itself along the
// ground towards its head (away from a robot lying or standing at its feet, the matches' commonest cause of
// a failed back get-up, docs/motion.md), and right after a shuffle (`last`) the back get-up. < 0: never.
// Shared by MotionSystem's autoGetUp and the get_up leaf.
enum class GetUpKind : std::uint8_t { kNone, kFront, kBack, kRoll, kShuffle };
GetUpKind chooseGetUp(bool lyingFront, int failedBackInARow, int rollAfter, int shuffleAfter = -1,
                      GetUpKind last = GetUpKind::kNone);

enum class JointOwner : std::uint8_t { kPosture, kScript, kGait, kHead };

struct MotionOutput {
  robot::JointArray velocity{};  // rad/s, for the he*/ae*/le* effectors
  robot::JointArray targets{};   // rad, what the controller aimed at
  std::array<JointOwner, robot::kMaxJointCount> owner{};
  std::uint32_t rejected = 0;  // joints the controller rejected (NaN angle or target): velocity 0
  std::string error;           // empty, or why the last request could not be followed (unknown name)
};

struct MotionConfig {
  std::size_t jointCount = robot::kHingeCount;
  double gain = JointController::kDefaultGain;
  // The gain of the joints a script drives, whatever `gain` is: the shipped scripts were tuned with 10,
  // and a get-up or kick played with the agent's walking gain (8) is too slow to work. 0: use `gain`.
  double scriptGain = JointController::kDefaultGain;
  double blendTime = 0.3;      // s, hand-over fade
  double gaitBlendTime = 0.5;  // s, fade between two gaits
  double headMaxSpeed = 4.0;   // rad/s
  std::string defaultGait = "omni";
  bool balance = true;  // gyro/accelerometer feedback in the gait (also needs the gait's enabled)
  bool autoGetUp = true;
  // The robot type (0-4). A script NAME is played from NAME_typeT (e.g. getup_back_type1.mot) when that
  // file exists for this type, so scripts can be tuned per body; otherwise from NAME.
  int robotType = 0;
  std::string getUpFront = "getup_front";
  std::string getUpBack = "getup_back";
  // The escalation after failed back get-ups (chooseGetUp): the script that rolls the robot from its back
  // onto its front, played after rollAfterFailedBack failed back get-ups in a row (0: at once; < 0: never,
  // also when the script is not loaded). A back get-up counts as failed when the robot lies again without
  // having stood for getUpStoodTime.
  std::string getUpRoll = "roll_to_front";
  // Session 14: -1 (was 1). The roll after a failed back get-up put the robot face down ~7.7 s after the
  // fall and up at ~10.5 s in matches, later than the shuffle and rock-up (docs/motion.md "Session 14").
  int rollAfterFailedBack = -1;
  // Session 14: a fall's first get-up from the back is the roll when the request says robotAtFeet (at the
  // fall, or while the first back get-up still rests before its rock-up), if the roll script is loaded.
  bool rollFirstIfRobotAtFeet = false;
  // The same for the request's ballAtFeet (bench falls 13-14: the rock-up's legs land on the ball).
  bool rollFirstIfBallAtFeet = false;
  // Session 15: every fall's first get-up from the back is the roll, whatever the request says (its
  // rollRight still picks the side). Shipped on with rollAfterFailedBack 1 (docs/motion.md "Session 15":
  // in 12 short matches all agents' stretches down over 10 s 32 -> 16; either alone 32 and 22).
  bool rollFirstFromBack = false;
  // The other escalation (chooseGetUp; the roll, when loaded, comes first): after shuffleAfterFailedBack
  // failed back get-ups in a row the shuffle script, then the back get-up (< 0 or not loaded: never).
  std::string getUpShuffle = "shuffle_back";
  int shuffleAfterFailedBack = 1;
  // A request's feetBlocked makes the shuffle come first, before any back get-up has failed (the get-up
  // from the back then takes the shuffle's 1.95 s more, but its rock-up has room).
  bool shuffleFirstIfFeetBlocked = true;
  // Seconds a fall's back get-ups may hold their rest (the script's entry=after_shuffle line, before the
  // rock-up) beyond its wait while the request says robotAtFeet: in matches a robot standing at the feet
  // leaves within ~1.3 s (median), and a rock-up into it fails about half the time. 0: never hold.
  double holdRestWhileRobotAtFeet = 0;
  // The back get-up that follows a shuffle starts at its script's line marked entry=after_shuffle (false:
  // at line 0). The shuffle ends lying flat with the arms spread, what the shipped back scripts' line 0
  // (arms spread, 0.5-0.6 s) is for, so they mark line 1, 1.05 s at rest in the stand posture: the rock-up
  // needs the rest (a shorter one, 0.3-0.8 s, cost get-ups on bench_motion_getup falls 11 and 12).
  bool entryAfterShuffle = true;
  // The back get-up played right after a shuffle (the rock-up after a failed one), when it is loaded
  // (its NAME_typeT variant for this body, or NAME); empty or not loaded: getUpBack. It starts at its own
  // entry=after_shuffle line. docs/motion.md "Session 12". Session 13: the shipped getup_back_after_shuffle
  // (every body's getup_back with 0.6 s at rest there instead of 1.05 s) makes each failed cycle 0.45 s
  // shorter with the rock-up as sure on the bench, but with failIfFallingBack six short and six full
  // matches had more stretches down over 10 s for both teams, so it is not the default until a series
  // says otherwise (docs/soccer.md "Session 13: the shorter failed cycle in matches").
  std::string getUpBackAfterShuffle;
  double getUpStoodTime = 1.5;  // s upright (the fall detector) that count as up: the failures reset
  // Cut a get-up whose torso rose and that lies again (the next starts at once) instead of playing its
  // remaining lines on the ground (~1.5 s for getup_back).
  bool cutFailedGetUp = true;
  // A get-up (autoGetUp) that lies (the fall detector: more than ~70 deg from vertical for 0.3 s) at or
  // after its script's line marked fail=lying has failed and is cut as well (with cutFailedGetUp): the
  // shipped back scripts rock up to sitting in lines 2-5 and mark line 6 (the push), where the torso is up.
  bool failIfLyingMark = true;
  // Session 12: how long a get-up at or after that line must be more than ~70 deg from vertical to have
  // failed (0: at once). 0.3 s, the fall detector's lying time, is the behaviour before; with 0.1 the torso
  // falling back after a rock-up is cut 0.2 s sooner and the shuffle starts in the same cycle: bench falls
  // 1, 8, 11-14 the same within 10 s (held-out seeds included), but two short matches were worse, so the
  // default stays 0.3 until a series says otherwise (docs/motion.md "Session 12").
  double failIfLyingTime = 0.3;
  // ... and the check starts this many lines before the fail=lying line (0: at it).
  int failIfLyingEarlyLines = 0;
  // Session 13: a get-up (autoGetUp) whose torso falls back after its rock-up has failed as soon as that is
  // clear, without waiting to lie (with cutFailedGetUp and failIfLyingMark): from fallingBackEarlyLines
  // lines before its fail=lying line on, the torso's tilt (StanceBalance's pitch: the gyro integrated, pulled
  // by the accelerometer) beyond fallingBackTilt deg from vertical and at least fallingBackRise deg beyond
  // the lowest tilt since the check began, while the gyro says it tips backwards faster than
  // fallingBackRate deg/s. A rock-up that works passes below ~30 deg in line 5 and stays below ~40 deg
  // after; a torso half up (no rate) is not cut. Bench falls 1, 8, 11-14 (held-out seeds included): no
  // rock-up that worked was cut, the failed cycle 0.35 s shorter; but in matches (with the shorter rest
  // after a shuffle, getUpBackAfterShuffle) the stretches down over 10 s rose for both teams, so it is off
  // (the behaviour before) until a series says otherwise (docs/motion.md and docs/soccer.md "Session 13").
  bool failIfFallingBack = false;
  double fallingBackTilt = 60;  // deg
  double fallingBackRise = 15;  // deg
  double fallingBackRate = 60;  // deg/s
  int fallingBackEarlyLines = 1;
  // The ankles' lean feedback on script lines with `lean=` and while settling (balance.hpp).
  StanceGains stance;
  // After a get-up script ends, the robot holds the stand posture (lean feedback on) until the gyro and
  // the lean have been quiet for settleQuietTime, at most settleMaxTime, before a walk or another script
  // starts: a robot that has just risen still sways, and a walk started then tips it over.
  double settleMaxTime = 2.0;    // s
  double settleQuietTime = 0.3;  // s
  double settleQuietRate = 20;   // deg/s, |gyro| below it counts as quiet
  double settleQuietLean = 8;    // deg, |lean| and |roll| below it count as quiet
};

class MotionSystem {
 public:
  MotionSystem(MotionConfig config, ScriptLibrary scripts, std::map<std::string, Gait> gaits);

  // Loads `confDir`/motions/*.mot and `confDir`/gaits/*.xml; problems are appended to `errors` and the
  // good files kept. Throws MotionFileError when the default gait is missing.
  static MotionSystem fromConf(const std::filesystem::path& confDir, MotionConfig config,
                               std::vector<std::string>& errors);

  const MotionOutput& step(const MotionInput& input, const MotionRequest& request);
  // The agent beamed: the server puts the robot upright with its joint angles kept. A get-up (or any
  // script) still running would go on from its lying pose and throw the standing robot over, so it stops;
  // the fall detector and the get-up escalation start again from upright, the gait from rest. Nothing
  // changes for a robot upright and not getting up.
  void placedUpright();
  // The agent will beam a lying robot (or one getting up) as soon as its joints are in the stand posture:
  // while on, no get-up starts or goes on, scripts and the gait stop, and the request's posture is held.
  // placedUpright() or holdForBeam(false) ends it. (Session 15: beamed at half time in the rock-up's squat,
  // a robot was put upright and fell at once, down another 8 s; docs/motion.md "Session 15".)
  void holdForBeam(bool on) { beamHold_ = on; }
  bool holdingForBeam() const { return beamHold_; }
  // A get-up script is running (started by autoGetUp or requested).
  bool gettingUp() const { return player_.running() && isGetUp(activeScript_); }
  // The largest difference between `angles` and the stand posture over the arm and leg joints, rad.
  static double standPostureError(const robot::JointArray& angles);

  void setBalance(bool on) { config_.balance = on; }
  bool balance() const { return config_.balance; }
  void setAutoGetUp(bool on) { config_.autoGetUp = on; }

  JointController& controller() { return controller_; }
  const ScriptLibrary& scripts() const { return scripts_; }
  const GaitGenerator& gait() const { return gait_; }
  const ScriptPlayer& scriptPlayer() const { return player_; }
  const FallDetector& fallDetector() const { return fall_; }
  bool scriptActive() const { return scriptActive_; }  // running, or finished and holding
  bool scriptRunning() const { return player_.running(); }
  bool settling() const { return settling_; }           // holding still after a get-up
  int failedBackGetUps() const { return failedBack_; }  // failed back get-ups in a row (autoGetUp)
  int getUpsStarted() const { return getUpsStarted_; }  // get-ups autoGetUp started (cuts included)
  const StanceBalance& stanceBalance() const { return stance_; }
  const std::string& activeScript() const { return activeScript_; }
  bool activeScriptMirrored() const { return activeMirrored_; }
  const MotionOutput& output() const { return out_; }

 private:
  void startScript(const std::string& name, bool mirrored, double now, const MotionInput& in,
                   std::size_t firstLine = 0);
  // The script to play for `name`: its per-type variant when loaded, else `name` itself (nullptr: neither).
  const MotionScript* findScript(const std::string& name) const;
  void handleScriptRequest(const MotionRequest& r, const MotionInput& in);
  bool isGetUp(const std::string& name) const;
  void updateSettling(const MotionInput& in, double dt);
  const robot::JointArray* posture(const std::string& name);

  MotionConfig config_;
  ScriptLibrary scripts_;
  std::map<std::string, Gait> gaits_;
  JointController controller_;
  JointController scriptController_;
  ScriptPlayer player_;
  GaitGenerator gait_;
  BalanceFeedback balanceFeedback_;
  FallDetector fall_;
  MotionOutput out_;

  std::optional<double> lastTime_;
  bool scriptActive_ = false;
  std::string activeScript_;
  bool activeMirrored_ = false;
  std::uint32_t activeRun_ = 0;     // counts script starts: each start is a new source
  std::uint32_t requestedRun_ = 0;  // the request's scriptRun of the running script
  bool autoGetUpActive_ = false;
  void updateGetUpEscalation(double dt);
  // Holds a back get-up's rest while the request says robotAtFeet (MotionConfig::holdRestWhileRobotAtFeet).
  void holdRestForRobotAtFeet(const MotionRequest& r, double now, double dt);
  // The failIfFallingBack check for the running get-up, whose script marks fail=lying at `failFrom`
  // (updates the lowest tilt since it began).
  bool fallingBackPastRockUp(bool gettingUp, std::optional<std::size_t> failFrom);
  double lowestTilt_ = 0;  // deg, since the falling-back check began (valid while watchingFallBack_)
  bool watchingFallBack_ = false;
  // Set when failIfFallingBack cut a get-up whose torso was still on its way down: until the fall detector
  // reports lying, the next get-up does not count the fall detector's upright as having risen (its filtered
  // up direction lags the fall and passes upright; the shuffle would be cut as "rose and fell").
  bool landing_ = false;
  GetUpKind lastGetUp_ = GetUpKind::kNone;  // the last get-up autoGetUp started, until the robot stood
  bool rose_ = false;                       // the torso was upright during that get-up
  int failedBack_ = 0;
  double restHeld_ = 0;  // s this fall's back get-up rests have been held beyond their wait
  // The running get-up is the fall's first, a back get-up (feetBlocked may switch it).
  bool firstBackGetUp_ = false;
  int getUpsStarted_ = 0;
  double uprightFor_ = 0;
  StanceBalance stance_;
  bool settling_ = false;
  double settleStart_ = 0;
  double quietFor_ = 0;
  bool wasGetUpRunning_ = false;

  std::string postureName_ = "stand";
  robot::JointArray postureTargets_{};
  std::uint32_t postureGeneration_ = 0;

  // Per joint: the source it followed last cycle, and the fade from the old target.
  std::array<std::uint64_t, robot::kMaxJointCount> source_{};
  robot::JointArray blendFrom_{};
  robot::JointArray blendAlpha_{};
  robot::JointArray speedCaps_{};
  bool first_ = true;
  bool beamHold_ = false;
};

}  // namespace roost::motion
