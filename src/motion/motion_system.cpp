#include "roost/motion/motion_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "roost/motion/gait_loader.hpp"
#include "roost/motion/posture.hpp"

namespace roost::motion {

namespace {

constexpr std::uint64_t kSourcePosture = 0;
constexpr std::uint64_t kSourceScript = 1ull << 32;
constexpr std::uint64_t kSourceGait = 2ull << 32;
constexpr std::uint64_t kSourceHead = 3ull << 32;

double smoothstep(double e) {
  return e * e * (3 - 2 * e);
}

Gait takeDefaultGait(const std::map<std::string, Gait>& gaits, const std::string& name) {
  const auto it = gaits.find(name);
  if (it == gaits.end()) throw std::invalid_argument("MotionSystem: default gait '" + name + "' not loaded");
  return it->second;
}

}  // namespace

GetUpKind chooseGetUp(bool lyingFront, int failedBackInARow, int rollAfter, int shuffleAfter,
                      GetUpKind last) {
  if (lyingFront) return GetUpKind::kFront;
  if (last == GetUpKind::kShuffle) return GetUpKind::kBack;  // moved away: now the rock-up
  if (rollAfter >= 0 && failedBackInARow >= rollAfter) return GetUpKind::kRoll;
  if (shuffleAfter >= 0 && failedBackInARow >= shuffleAfter) return GetUpKind::kShuffle;
  return GetUpKind::kBack;
}

MotionSystem::MotionSystem(MotionConfig config, ScriptLibrary scripts, std::map<std::string, Gait> gaits)
    : config_(std::move(config)),
      scripts_(std::move(scripts)),
      gaits_(std::move(gaits)),
      controller_(config_.jointCount, config_.gain),
      scriptController_(config_.jointCount, config_.scriptGain > 0 ? config_.scriptGain : config_.gain),
      gait_(takeDefaultGait(gaits_, config_.defaultGait)) {
  postureTargets_ = standPosture();
  out_.targets = postureTargets_;
}

MotionSystem MotionSystem::fromConf(const std::filesystem::path& confDir, MotionConfig config,
                                    std::vector<std::string>& errors) {
  ScriptLibrary scripts;
  auto scriptErrors = scripts.loadDirectory(confDir / "motions");
  errors.insert(errors.end(), scriptErrors.begin(), scriptErrors.end());
  auto gaits = loadGaitDirectory(confDir / "gaits", errors);
  if (!gaits.count(config.defaultGait)) {
    throw MotionFileError((confDir / "gaits").string(), 0,
                          "default gait '" + config.defaultGait + "' is missing or failed to load");
  }
  for (const auto* name : {&config.getUpFront, &config.getUpBack}) {
    if (config.autoGetUp && !scripts.find(*name)) {
      errors.push_back((confDir / "motions").string() + ": get-up script '" + *name + "' is missing");
    }
  }
  return MotionSystem(std::move(config), std::move(scripts), std::move(gaits));
}

const robot::JointArray* MotionSystem::posture(const std::string& name) {
  if (name != postureName_) {
    const auto p = postureByName(name);
    if (!p) return nullptr;
    postureName_ = name;
    postureTargets_ = *p;
    ++postureGeneration_;
  }
  return &postureTargets_;
}

const MotionScript* MotionSystem::findScript(const std::string& name) const {
  if (config_.robotType != 0) {
    if (const MotionScript* variant = scripts_.find(name + "_type" + std::to_string(config_.robotType))) {
      return variant;
    }
  }
  return scripts_.find(name);
}

void MotionSystem::startScript(const std::string& name, bool mirrored, double now, const MotionInput&,
                               std::size_t firstLine) {
  const MotionScript* script = findScript(name);
  if (!script) {
    out_.error = "unknown script '" + name + "'";
    return;
  }
  player_.start(*script, now, out_.targets, mirrored, firstLine);
  watchingFallBack_ = false;
  scriptActive_ = true;
  settling_ = false;
  activeScript_ = name;
  activeMirrored_ = mirrored;
  ++activeRun_;
}

double MotionSystem::standPostureError(const robot::JointArray& angles) {
  const robot::JointArray& stand = standPosture();
  double error = 0;
  for (std::size_t i = 2; i < robot::kHingeCount; ++i)  // 0, 1: the head
    error = std::max(error, std::abs(angles[i] - stand[i]));
  return error;
}

bool MotionSystem::isGetUp(const std::string& name) const {
  return name == config_.getUpFront || name == config_.getUpBack || name == config_.getUpRoll ||
         name == config_.getUpShuffle ||
         (!config_.getUpBackAfterShuffle.empty() && name == config_.getUpBackAfterShuffle);
}

void MotionSystem::updateGetUpEscalation(double dt) {
  const bool upright = fall_.state() == BodyState::kUpright;
  if (fall_.fallen()) landing_ = false;
  if (upright && autoGetUpActive_ && player_.running() && !landing_) rose_ = true;
  uprightFor_ = upright ? uprightFor_ + dt : 0;
  if (uprightFor_ >= config_.getUpStoodTime - 1e-9) {  // up: the get-ups so far did their job
    failedBack_ = 0;
    lastGetUp_ = GetUpKind::kNone;
    restHeld_ = 0;
  }
}

void MotionSystem::holdRestForRobotAtFeet(const MotionRequest& r, double now, double dt) {
  const bool atRest = autoGetUpActive_ && player_.running() && lastGetUp_ == GetUpKind::kBack &&
                      player_.script().entryAfterShuffleLine() > 0 &&
                      player_.lineIndex() == player_.script().entryAfterShuffleLine();
  const bool hold = atRest && r.robotAtFeet && restHeld_ + dt <= config_.holdRestWhileRobotAtFeet + 1e-9;
  player_.hold(hold);
  // Only the time beyond the rest's own wait counts against the budget.
  if (hold && player_.lineElapsed(now) >= player_.script().lines[player_.lineIndex()].wait) restHeld_ += dt;
}

bool MotionSystem::fallingBackPastRockUp(bool gettingUp, std::optional<std::size_t> failFrom) {
  const bool watching =
      config_.failIfFallingBack && config_.failIfLyingMark && gettingUp && failFrom &&
      static_cast<long>(player_.lineIndex()) + config_.fallingBackEarlyLines >= static_cast<long>(*failFrom);
  if (!watching) {
    watchingFallBack_ = false;
    return false;
  }
  const double tilt = -robot::radToDeg(stance_.pitch());  // deg from vertical, backwards positive
  lowestTilt_ = watchingFallBack_ ? std::min(lowestTilt_, tilt) : tilt;
  watchingFallBack_ = true;
  const double backwardsRate = -robot::radToDeg(stance_.pitchRate());  // deg/s
  return tilt > config_.fallingBackTilt && tilt >= lowestTilt_ + config_.fallingBackRise &&
         backwardsRate > config_.fallingBackRate;
}

void MotionSystem::updateSettling(const MotionInput& in, double dt) {
  if (!settling_) return;
  const double lean = robot::degToRad(config_.settleQuietLean);
  const bool quiet = stance_.gyro().norm() < robot::degToRad(config_.settleQuietRate) &&
                     std::abs(stance_.pitch()) < lean && std::abs(stance_.roll()) < lean;
  quietFor_ = quiet ? quietFor_ + dt : 0;
  if (quietFor_ >= config_.settleQuietTime - 1e-9 || in.time - settleStart_ >= config_.settleMaxTime) {
    settling_ = false;
  }
}

void MotionSystem::placedUpright() {
  beamHold_ = false;
  // A robot beamed standing (the usual case) keeps everything as it was.
  if (fall_.state() == BodyState::kUpright && !autoGetUpActive_ && !settling_) return;
  player_.stop();
  scriptActive_ = false;
  autoGetUpActive_ = false;
  wasGetUpRunning_ = false;
  settling_ = false;
  rose_ = false;
  landing_ = false;
  firstBackGetUp_ = false;
  failedBack_ = 0;
  restHeld_ = 0;
  lastGetUp_ = GetUpKind::kNone;
  uprightFor_ = 0;
  fall_.reset();
  gait_.reset();
}

void MotionSystem::handleScriptRequest(const MotionRequest& r, const MotionInput& in) {
  if (r.kind != MotionRequest::Kind::kScript) {
    // A running script finishes unless interrupted; a finished one lets go.
    if (scriptActive_ && (!player_.running() || r.interrupt)) {
      player_.stop();
      scriptActive_ = false;
      autoGetUpActive_ = false;
    }
    return;
  }
  const bool same = scriptActive_ && activeScript_ == r.script && activeMirrored_ == r.mirrored &&
                    requestedRun_ == r.scriptRun;
  if (same) return;
  if (player_.running() && !r.interrupt) return;
  if (!gait_.idle()) {
    if (!r.interrupt) return;  // the gait stops first (it is not asked to walk this cycle)
    gait_.reset();
  }
  if (!findScript(r.script)) {
    out_.error = "unknown script '" + r.script + "'";
    return;
  }
  startScript(r.script, r.mirrored, in.time, in);
  requestedRun_ = r.scriptRun;
  autoGetUpActive_ = false;
}

const MotionOutput& MotionSystem::step(const MotionInput& in, const MotionRequest& r) {
  double dt = 0.02;
  if (std::isfinite(in.time)) {
    if (lastTime_) dt = std::clamp(in.time - *lastTime_, 0.0, 0.1);
    lastTime_ = in.time;
  }
  out_.error.clear();

  fall_.update(in.acc, dt);
  stance_.update(in.gyroDegPerSec, in.acc, dt);
  updateSettling(in, dt);
  updateGetUpEscalation(dt);
  if (beamHold_) {
    // About to be beamed upright: no script (a get-up would go on from its lying pose), no gait.
    if (scriptActive_) player_.stop();
    scriptActive_ = false;
    autoGetUpActive_ = false;
    wasGetUpRunning_ = false;
    settling_ = false;
    gait_.reset();
  }
  bool gettingUp = autoGetUpActive_ && player_.running();
  // A get-up that raised the torso and lies again has failed: it is cut, and the next one starts now. So
  // has one that lies once it is past its script's fail=lying line (after the rock-up): the torso did not
  // come up, and the rest of the script would be played on the ground.
  const auto failFrom = player_.script().failIfLyingFrom();
  const bool pastRockUp =
      config_.failIfLyingMark && failFrom &&
      static_cast<long>(player_.lineIndex()) + config_.failIfLyingEarlyLines >= static_cast<long>(*failFrom);
  const bool fallingBack = fallingBackPastRockUp(gettingUp, failFrom);
  const bool lyingPastRockUp =
      (pastRockUp &&
       (fall_.fallen() || (fall_.lyingFor() > 0 && fall_.lyingFor() >= config_.failIfLyingTime))) ||
      fallingBack;
  bool cutNow = false;
  if (config_.cutFailedGetUp && gettingUp && ((fall_.fallen() && rose_) || lyingPastRockUp)) {
    gettingUp = false;
    cutNow = !fall_.fallen();  // lying, though the fall detector does not say so yet
    landing_ = fallingBack && cutNow;
  }
  const bool shuffleFirst = config_.shuffleFirstIfFeetBlocked && r.feetBlocked && failedBack_ == 0 &&
                            findScript(config_.getUpShuffle) != nullptr;
  const bool rollWanted = (config_.rollFirstFromBack || (config_.rollFirstIfRobotAtFeet && r.robotAtFeet) ||
                           (config_.rollFirstIfBallAtFeet && r.ballAtFeet)) &&
                          failedBack_ == 0 && findScript(config_.getUpRoll) != nullptr;
  if (rollWanted && gettingUp && lastGetUp_ == GetUpKind::kBack && firstBackGetUp_ &&
      player_.lineIndex() <= player_.script().entryAfterShuffleLine()) {
    // The first back get-up is still at rest before its rock-up and a robot or the ball is at the feet: the
    // roll now (no failure counted; the front get-up follows it once the robot lies face down).
    gait_.reset();
    startScript(config_.getUpRoll, r.rollRight, in.time, in);
    lastGetUp_ = GetUpKind::kRoll;
    firstBackGetUp_ = false;
    rose_ = false;
    ++getUpsStarted_;
  }
  if (shuffleFirst && gettingUp && lastGetUp_ == GetUpKind::kBack && firstBackGetUp_ &&
      player_.lineIndex() <= player_.script().entryAfterShuffleLine()) {
    // The first back get-up is still at rest before its rock-up and the feet are blocked: the shuffle now
    // (neither a success nor a failure; the back get-up follows it).
    gait_.reset();
    startScript(config_.getUpShuffle, false, in.time, in);
    lastGetUp_ = GetUpKind::kShuffle;
    rose_ = false;
    ++getUpsStarted_;
  }
  if (config_.autoGetUp && (fall_.fallen() || cutNow) && !gettingUp && !beamHold_) {
    if (lastGetUp_ == GetUpKind::kBack) {
      ++failedBack_;
    } else if (lastGetUp_ == GetUpKind::kRoll) {
      failedBack_ = 0;  // rolled (onto the front, or not): the back get-up has its turn again
    }
    // (After a shuffle the robot lies as planned: neither a success nor a failure.)
    const bool rollFirst = rollWanted && lastGetUp_ == GetUpKind::kNone;  // the fall's first get-up
    const int rollAfter = rollFirst ? 0 : findScript(config_.getUpRoll) ? config_.rollAfterFailedBack : -1;
    const int shuffleAfter = shuffleFirst                       ? 0
                             : findScript(config_.getUpShuffle) ? config_.shuffleAfterFailedBack
                                                                : -1;
    const bool lyingFront = cutNow ? fall_.up().y() < 0 : fall_.state() == BodyState::kLyingFront;
    const GetUpKind kind = chooseGetUp(lyingFront, failedBack_, rollAfter, shuffleAfter, lastGetUp_);
    const bool afterShuffle = kind == GetUpKind::kBack && lastGetUp_ == GetUpKind::kShuffle;
    const bool otherBack = afterShuffle && !config_.getUpBackAfterShuffle.empty() &&
                           findScript(config_.getUpBackAfterShuffle) != nullptr;
    const auto& name = kind == GetUpKind::kFront     ? config_.getUpFront
                       : kind == GetUpKind::kRoll    ? config_.getUpRoll
                       : kind == GetUpKind::kShuffle ? config_.getUpShuffle
                       : otherBack                   ? config_.getUpBackAfterShuffle
                                                     : config_.getUpBack;
    if (const MotionScript* script = findScript(name)) {
      gait_.reset();
      const std::size_t entry =
          afterShuffle && config_.entryAfterShuffle ? script->entryAfterShuffleLine() : 0;
      startScript(name, kind == GetUpKind::kRoll && r.rollRight, in.time, in, entry);
      firstBackGetUp_ = kind == GetUpKind::kBack && lastGetUp_ == GetUpKind::kNone;
      autoGetUpActive_ = true;
      lastGetUp_ = kind;
      rose_ = false;
      ++getUpsStarted_;
    } else {
      out_.error = "fallen, but get-up script '" + name + "' is not loaded";
    }
  } else if (!gettingUp && !beamHold_) {
    // While settling after a get-up, only another get-up may start (a kick waits like the walk does).
    const bool deferred = settling_ && r.kind == MotionRequest::Kind::kScript && !isGetUp(r.script);
    if (!deferred) {
      handleScriptRequest(r, in);
    } else if (scriptActive_ && !player_.running()) {
      player_.stop();  // the finished get-up lets go: the settling stand posture takes over
      scriptActive_ = false;
    }
  }

  // The gait.
  const std::string& gaitName = r.gait.empty() ? config_.defaultGait : r.gait;
  if (r.kind == MotionRequest::Kind::kWalk && gaitName != gait_.gait().name) {
    const auto it = gaits_.find(gaitName);
    if (it != gaits_.end()) {
      gait_.setGait(it->second, config_.gaitBlendTime);
    } else {
      out_.error = "unknown gait '" + gaitName + "'";
    }
  }
  const bool walkWanted = r.kind == MotionRequest::Kind::kWalk && !scriptActive_ && !settling_ && !beamHold_;
  if (walkWanted || !gait_.idle()) gait_.step(dt, r.walk, walkWanted);
  const bool gaitActive = !gait_.idle();
  const auto& gains = gait_.gait().balance;
  const bool balanceOn = gaitActive && config_.balance && gains.enabled;
  if (balanceOn) {
    balanceFeedback_.update(gains, in.gyroDegPerSec, in.acc);
  } else {
    balanceFeedback_.reset();
  }
  robot::JointArray gaitTargets = gait_.frame().targets;
  if (balanceOn) balanceFeedback_.apply(gaitTargets, gait_.envelope());
  const std::uint32_t gaitOwned = gait_.frame().owned;

  // The posture for everything else.
  static const std::string kStand = "stand";
  const std::string& postureName = settling_ ? kStand : r.posture;
  if (!posture(postureName)) out_.error = "unknown posture '" + postureName + "'";

  holdRestForRobotAtFeet(r, in.time, dt);
  const ScriptFrame* sf = scriptActive_ ? &player_.step(in.time, in.angles) : nullptr;
  const bool getUpRunning = player_.running() && isGetUp(activeScript_);
  if (wasGetUpRunning_ && !player_.running() && player_.finished()) {
    settling_ = true;
    settleStart_ = in.time;
    quietFor_ = 0;
  }
  wasGetUpRunning_ = getUpRunning;
  if (autoGetUpActive_ && !player_.running()) {
    // The get-up is over: hand back to the request (a finished get-up does not hold its last pose).
    autoGetUpActive_ = false;
    scriptActive_ = false;
  }

  for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
    const std::uint32_t bit = 1u << i;
    JointOwner owner;
    double target;
    double cap = 0;
    std::uint64_t source;
    if (sf && (sf->owned & bit)) {
      owner = JointOwner::kScript;
      target = sf->targets[i];
      cap = sf->speedCaps[i];
      source = kSourceScript | activeRun_;
    } else if (r.head && i < 2) {
      owner = JointOwner::kHead;
      target = (*r.head)[i];
      cap = config_.headMaxSpeed;
      source = kSourceHead;
    } else if (gaitActive && (gaitOwned & bit)) {
      owner = JointOwner::kGait;
      target = gaitTargets[i];
      source = kSourceGait;
    } else {
      owner = JointOwner::kPosture;
      target = postureTargets_[i];
      source = kSourcePosture | postureGeneration_;
    }
    if (first_) {
      source_[i] = source;
      blendAlpha_[i] = 1;
    } else if (source != source_[i]) {
      source_[i] = source;
      const bool fade = owner != JointOwner::kScript && std::isfinite(out_.targets[i]);
      blendFrom_[i] = out_.targets[i];
      blendAlpha_[i] = fade ? 0 : 1;
    }
    if (blendAlpha_[i] < 1) {
      blendAlpha_[i] = config_.blendTime > 0 ? std::min(1.0, blendAlpha_[i] + dt / config_.blendTime) : 1.0;
      target = blendFrom_[i] + smoothstep(blendAlpha_[i]) * (target - blendFrom_[i]);
    }
    out_.targets[i] = target;
    out_.owner[i] = owner;
    speedCaps_[i] = cap;
  }
  first_ = false;
  if (sf && sf->lean) {
    stance_.apply(config_.stance, *sf->lean, out_.targets, sf->owned);
  } else if (settling_) {
    std::uint32_t postureOwned = 0;
    for (std::size_t i = 0; i < robot::kMaxJointCount; ++i)
      if (out_.owner[i] == JointOwner::kPosture) postureOwned |= 1u << i;
    stance_.apply(config_.stance, 0, out_.targets, postureOwned);
  }

  const auto control = controller_.step(in.angles, out_.targets, speedCaps_);
  out_.velocity = control.velocity;
  out_.rejected = control.rejected;
  if (sf && sf->owned) {
    const auto scripted = scriptController_.step(in.angles, out_.targets, speedCaps_);
    for (std::size_t i = 0; i < robot::kMaxJointCount; ++i) {
      if (out_.owner[i] == JointOwner::kScript) out_.velocity[i] = scripted.velocity[i];
    }
  }
  return out_;
}

}  // namespace roost::motion
