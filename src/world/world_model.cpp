#include "roost/world/world_model.hpp"

#include <algorithm>
#include <cmath>

#include "roost/world/angles.hpp"

namespace roost::world {

namespace {
constexpr double kMaxStep = 5.0;     // s: longer gaps (a paused server) are predicted as this long
constexpr double kNearPlayer = 2.0;  // m: closer than this, a player's parts are converted one by one
}  // namespace

WorldModel::WorldModel(WorldModelConfig config)
    : config_(std::move(config)),
      teamName_(config_.teamName),
      unum_(config_.unum),
      field_(config_.side == protocol::Side::kUnknown ? protocol::Side::kLeft : config_.side),
      body_(config_.body),
      localizer_(config_.localizer),
      ball_(config_.ball),
      players_(config_.players) {
  report_.rejected.reserve(16);
  landmarks_.reserve(8);
  lines_.reserve(32);
}

void WorldModel::addOdometry(const Odometry& odometry) {
  odometry_ = odometry_ ? compose(*odometry_, odometry) : odometry;
}

void WorldModel::notifyBeam(double x, double y, double rotDeg) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(rotDeg)) return;
  // The server clamps X to [-15, 0], Y to [-10, 10] and adds uniform noise of +-0.05 m and +-10 deg.
  const double sx = 0.05 / std::sqrt(3.0), sr = degToRad(10) / std::sqrt(3.0);
  Pose2 pose{{std::clamp(x, -15.0, 0.0), std::clamp(y, -10.0, 10.0)}, degToRad(rotDeg)};
  localizer_.reset(pose, Eigen::Vector3d(sx * sx * 4, sx * sx * 4, sr * sr * 4).asDiagonal());
  poseConfirmedAt_ = time_;
  body_.placedUpright();
}

const UpdateReport& WorldModel::update(const protocol::Perception& p) {
  report_.rejected.clear();
  report_.vision = false;
  report_.localization = {};
  teamMessages_.clear();

  const double dt = advanceTime(p);
  if (p.gameState) readGameState(*p.gameState);
  readBody(p, dt);
  predict(dt);
  if (p.vision) readVision(*p.vision);
  for (const auto& h : p.heard)
    readHear(h);
  players_.ageOut(time_);
  return report_;
}

double WorldModel::advanceTime(const protocol::Perception& p) {
  double dt = config_.cycle;
  if (p.time) {
    if (auto bad = checkFinite("time", *p.time); bad || *p.time < 0) {
      reject(bad ? *bad : "time: negative (" + std::to_string(*p.time) + ")");
      time_ += dt;
      return dt;
    }
    if (haveTime_ && *p.time < time_) {
      reject("time: went back from " + std::to_string(time_) + " to " + std::to_string(*p.time));
      time_ += dt;
      return dt;
    }
    if (haveTime_) dt = std::min(*p.time - time_, kMaxStep);
    time_ = *p.time;
    haveTime_ = true;
  } else {
    time_ += dt;
  }
  return dt;
}

void WorldModel::readGameState(const protocol::GameState& gs) {
  if (gs.unum) {
    if (*gs.unum >= 0 && *gs.unum <= PlayerTracker::kMaxId) {
      if (*gs.unum > 0) unum_ = *gs.unum;
    } else {
      reject("GS unum: " + std::to_string(*gs.unum) + " outside [0, 11]");
    }
  }
  if (gs.side != protocol::Side::kUnknown) sideKnown_ = true;
  if (gs.side != protocol::Side::kUnknown && gs.side != field_.side()) {
    // The frame flips: nothing tracked so far is valid in it.
    field_ = Field(gs.side, field_.dims());
    localizer_.forget();
    ball_.forget();
    players_.clear();
  }
  if (gs.gameTime) {
    if (auto bad = checkFinite("GS t", *gs.gameTime)) {
      reject(*bad);
    } else {
      gameTime_ = *gs.gameTime;
    }
  }
  if (gs.playMode) playMode_ = gs.playMode;
}

void WorldModel::readBody(const protocol::Perception& p, double dt) {
  for (std::size_t i = 0; i < p.jointAnglesDeg.size(); ++i) {
    if (!p.jointAnglesDeg[i]) continue;
    const auto id = robot::jointAt(i);
    if (auto bad = checkJoint(id, *p.jointAnglesDeg[i], config_.limits)) {
      reject(*bad);
      continue;
    }
    body_.setJointAngle(id, degToRad(*p.jointAnglesDeg[i]));
  }

  body_.clearFootContacts();
  for (const auto& f : p.forces) {
    if (auto bad = checkForce(f, config_.limits)) {
      reject(*bad);
    } else {
      body_.setFootContact(f);
    }
  }

  std::optional<Eigen::Vector3d> gyro, acc;
  if (p.gyroDegPerSec) {
    if (auto bad = checkVector("GYR torso", *p.gyroDegPerSec, config_.limits.maxGyroDegPerSec)) {
      reject(*bad);
    } else {
      gyro = *p.gyroDegPerSec * (kPi / 180);
      gyroDegPerSec_ = *p.gyroDegPerSec;
    }
  }
  if (p.acceleration) {
    if (auto bad = checkVector("ACC torso", *p.acceleration, config_.limits.maxAcceleration)) {
      reject(*bad);
    } else {
      acc = *p.acceleration;
      acceleration_ = *p.acceleration;
    }
  }
  body_.update(gyro, acc, dt);
  readFallOdometry();
  // The gyro's turn replaces the motion layer's guess whenever there is a gyro reading.
  if (gyro) {
    if (!odometry_) odometry_ = Odometry{};
    odometry_->delta.z() = body_.orientation().lastYawDelta();
  }
}

void WorldModel::readFallOdometry() {
  const FallState fall = body_.fall().state();
  const bool leaning = body_.orientation().tiltAngle() > degToRad(config_.leanOdometryFromDeg);
  // Upright and not leaning (most cycles) the displacement is not used: FallOdometry skips the kinematics.
  const auto moved = fallOdometry_.update(body_, fall != FallState::kUpright || leaning);
  if (fall == FallState::kUpright) {
    // Leaning but not yet "falling": kept aside, it becomes part of the fall if one follows.
    if (moved && leaning) {
      lean_ += *moved;
    } else {
      lean_.setZero();
    }
    return;
  }
  // Falling, lying, getting up: the gait reports nothing useful; the soles on the ground tell the motion.
  Eigen::Vector2d delta = moved.value_or(Eigen::Vector2d::Zero()) + lean_;
  lean_.setZero();
  if (!odometry_) odometry_ = Odometry{};
  odometry_->delta.head<2>() = delta;
}

void WorldModel::predict(double dt) {
  Odometry odometry = odometry_.value_or(Odometry{});
  odometry_.reset();
  localizer_.predict(odometry, dt);
  const FallState fall = body_.fall().state();
  if (fall != FallState::kUpright) {
    // A fall (and getting up) moves the torso in ways no odometry reports.
    const double pos =
        fall == FallState::kFalling ? config_.fallingPositionNoise : config_.fallenPositionNoise;
    const double heading = config_.fallHeadingNoise;
    localizer_.inflate(Eigen::Vector3d(pos * pos, pos * pos, heading * heading).asDiagonal());
  }
  ball_.predict(dt);
  players_.predict(dt);
}

Eigen::Matrix2d WorldModel::fieldCovariance(const Eigen::Vector2d& local) const {
  const double r = std::max(local.norm(), 0.05);
  const auto& noise = config_.localizer.noise;
  const double sr = noise.rangeSigma(r), st = noise.bearingSigma(r) * r;
  Eigen::Matrix2d u;
  u.col(0) = local / r;
  u.col(1) = Eigen::Vector2d(-u(1, 0), u(0, 0));
  const Eigen::Matrix2d localCov = u * Eigen::Vector2d(sr * sr, st * st).asDiagonal() * u.transpose();

  const Pose2& pose = localizer_.pose();
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  Eigen::Matrix2d rot;
  rot << c, -s, s, c;
  Eigen::Matrix<double, 2, 3> j;
  j << 1, 0, -s * local.x() - c * local.y(), 0, 1, c * local.x() - s * local.y();
  return rot * localCov * rot.transpose() + j * localizer_.covariance() * j.transpose();
}

void WorldModel::readVision(const protocol::Vision& vision) {
  report_.vision = true;
  const CameraPose& camera = body_.camera();
  landmarks_.clear();
  lines_.clear();

  unsigned seen = 0;
  for (const auto& l : vision.landmarks) {
    auto what = [&] { return "See " + std::string(protocol::kLandmarkNames[static_cast<int>(l.id)]); };
    if (!polarPlausible(l.pos, config_.limits)) {
      reject(checkPolar(what(), l.pos, config_.limits).value_or("See: implausible (pol ...)"));
      continue;
    }
    const unsigned bit = 1u << static_cast<unsigned>(l.id);
    if (seen & bit) {
      reject(what() + ": seen twice in one message");
      continue;
    }
    seen |= bit;
    landmarks_.push_back({l.id, camera.toEgo(l.pos)});
  }
  for (std::size_t i = 0; i < vision.lines.size(); ++i) {
    const auto& l = vision.lines[i];
    if (!polarPlausible(l.begin, config_.limits) || !polarPlausible(l.end, config_.limits)) {
      const std::string what = "See L #" + std::to_string(i);
      auto bad = checkPolar(what, l.begin, config_.limits);
      reject(bad ? *bad : checkPolar(what, l.end, config_.limits).value_or("See: implausible (pol ...)"));
      continue;
    }
    lines_.push_back({camera.toEgo(l.begin).head<2>(), camera.toEgo(l.end).head<2>()});
  }

  // While falling or lying the camera pose (tilt from the gyro, head from the joints) is still good enough to
  // localize with, only less certain; without vision the torso's slide during a fall is never seen.
  const FallState fall = body_.fall().state();
  const double noiseScale = fall == FallState::kUpright   ? 1.0
                            : fall == FallState::kFalling ? config_.fallingVisionNoiseScale
                                                          : config_.fallenVisionNoiseScale;
  const bool hadPose = localizer_.initialized();
  const Pose2 before = localizer_.pose();
  report_.localization = localizer_.update(landmarks_, lines_, field_, noiseScale);
  if (report_.localization.reinitialized && hadPose) carryAlong(before);
  if (report_.localization.reinitialized ||
      (report_.localization.landmarksAccepted > 0 && localizer_.disagreementFrames() == 0)) {
    poseConfirmedAt_ = time_;
  }
  naive_.set(localizer_.lastTriangulation());  // the same triangulation, not computed twice
  readBall(vision);
  readPlayers(vision);
}

void WorldModel::carryAlong(const Pose2& before) {
  // What was seen since the landmarks last confirmed the pose was placed on the field with the old estimate:
  // its place relative to the robot is what was measured, so it moves with the pose. Older sightings and
  // teammates' messages are in field coordinates of their own and stay.
  const Pose2& after = localizer_.pose();
  const Eigen::Matrix2d extra = localizer_.covariance().topLeftCorner<2, 2>();
  if (ball_.known() && ballLastSeen_ && *ballLastSeen_ > poseConfirmedAt_) {
    ball_.moveWithPose(before, after, extra);
  }
  players_.moveWithPose(before, after, poseConfirmedAt_, extra);
}

void WorldModel::readBall(const protocol::Vision& vision) {
  if (vision.ball) {
    if (!polarPlausible(*vision.ball, config_.limits)) {
      reject(checkPolar("See B", *vision.ball, config_.limits).value_or("See: implausible (pol ...)"));
      return;
    }
    const Eigen::Vector3d ego = body_.camera().toEgo(*vision.ball);
    ballSeenEgo_ = ego;
    ballLastSeen_ = time_;
    if (localizer_.initialized()) {
      const Eigen::Vector2d local = ego.head<2>();
      ball_.update(pose().toField(local), fieldCovariance(local));
    }
    return;
  }
  ballSeenEgo_.reset();
  // Not seen although it should be in view: the estimate is probably wrong, let it spread.
  if (ball_.known() && localizer_.initialized()) {
    const Eigen::Vector2d local = pose().toLocal(ball_.position());
    const Eigen::Vector3d ego(local.x(), local.y(), field_.dims().ballRadius - config_.torsoHeight);
    if (local.norm() < 8 && inFieldOfView(body_.camera(), ego, 50)) ball_.inflatePosition(0.1);
  }
}

void WorldModel::readPlayers(const protocol::Vision& vision) {
  if (!localizer_.initialized()) return;
  for (const auto& player : vision.players) {
    const bool teammate = !teamName_.empty() && player.team == teamName_;
    if (teammate && player.id == unum_) continue;  // our own arms and feet
    if (player.id < 0 || player.id > PlayerTracker::kMaxId) {
      reject("See P " + player.team + ": id " + std::to_string(player.id) + " outside [0, 11]");
      continue;
    }
    // Far away all parts lie within a few degrees: their mean polar reading is as good as the mean of
    // their vectors and costs one conversion instead of five.
    protocol::Polar mean;
    int parts = 0;
    bool near = false;
    std::optional<double> headHeight;
    for (const auto& part : player.parts) {
      if (!polarPlausible(part.pos, config_.limits)) {
        const std::string what = "See P " + player.team + " " + std::to_string(player.id) + " " +
                                 std::string(protocol::kPlayerPartNames[static_cast<int>(part.part)]);
        reject(checkPolar(what, part.pos, config_.limits).value_or("See: implausible (pol ...)"));
        continue;
      }
      mean.distance += part.pos.distance;
      mean.horizontalDeg += part.pos.horizontalDeg;
      mean.verticalDeg += part.pos.verticalDeg;
      near |= part.pos.distance < kNearPlayer;
      ++parts;
      if (part.part == protocol::PlayerPart::kHead) {
        headHeight = body_.camera().toEgo(part.pos).z() + config_.torsoHeight;
      }
    }
    if (parts == 0) continue;
    Eigen::Vector2d local;
    if (near) {
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      for (const auto& part : player.parts) {
        if (polarPlausible(part.pos, config_.limits)) sum += body_.camera().toEgo(part.pos).head<2>();
      }
      local = sum / parts;
    } else {
      mean.distance /= parts;
      mean.horizontalDeg /= parts;
      mean.verticalDeg /= parts;
      local = body_.camera().toEgo(mean).head<2>();
    }
    Eigen::Matrix2d cov = fieldCovariance(local);
    cov.diagonal().array() += 0.1 * 0.1;  // the parts spread around the torso
    const bool fallen = headHeight && *headHeight < config_.fallenHeadHeight;
    players_.observe(teammate, player.id, pose().toField(local), cov, time_, fallen, true);
  }
}

const HeardTeamMessage* WorldModel::lastHeardFrom(int unum) const {
  if (unum < 1 || unum > PlayerTracker::kMaxId) return nullptr;
  const auto& heard = lastHeard_[static_cast<std::size_t>(unum)];
  return heard ? &*heard : nullptr;
}

void WorldModel::readHear(const protocol::HeardMessage& heard) {
  if (heard.self) {
    if (teamName_.empty()) teamName_ = heard.team;
    // Our own words are only kept for teamMessages(): the filters already know what they say.
    if (heard.team != teamName_) return;
    if (auto own = decodeTeamMessage(heard.message)) teamMessages_.push_back({*own, time_, true});
    return;
  }
  if (heard.team != teamName_) return;  // the other team's talk is not ours to decode
  std::string error;
  const auto message = decodeTeamMessage(heard.message, &error);
  if (!message) {
    reject("hear " + heard.team + " " + std::to_string(heard.time) + ": " + error);
    return;
  }
  teamMessages_.push_back({*message, time_, false});
  if (message->unum == unum_ || message->unum < 1 || message->unum > PlayerTracker::kMaxId) return;
  lastHeard_[static_cast<std::size_t>(message->unum)] = teamMessages_.back();

  const double poseVar = message->poseSigma * message->poseSigma;
  players_.observe(true, message->unum, message->pose.position, Eigen::Matrix2d::Identity() * poseVar, time_,
                   message->fallen, false);

  const bool ownBallStale = !ballLastSeen_ || time_ - *ballLastSeen_ > config_.heardBallWhenOwnOlder;
  if (message->ball && ownBallStale) {
    const auto& b = *message->ball;
    // Bring the teammate's ball to now: it was seen b.age before it was said, one cycle ago.
    const double age = b.age + config_.cycle;
    const double k = config_.ball.drag;
    const double travel = k > 1e-9 ? (1 - std::exp(-k * age)) / k : age;
    const double spread =
        b.sigma + config_.ball.accelerationNoise * age * age + 0.2 * b.velocity.norm() * age;
    ball_.update(b.position + b.velocity * travel, Eigen::Matrix2d::Identity() * spread * spread);
  }
}

std::string WorldModel::sayMessage() const {
  TeamMessage m;
  m.unum = unum_;
  m.pose = pose();
  m.poseSigma = std::sqrt(std::max(localizer_.covariance()(0, 0), localizer_.covariance()(1, 1)));
  if (!localizer_.initialized()) m.poseSigma = 100;
  m.fallen = fallen();
  if (ball_.known()) {
    TeamMessage::Ball b;
    b.position = ball_.position();
    b.velocity = ball_.velocity();
    const Eigen::Matrix2d c = ball_.positionCovariance();
    b.sigma = std::sqrt(std::max(c(0, 0), c(1, 1)));
    b.age = ballLastSeen_ ? time_ - *ballLastSeen_ : 10;
    m.ball = b;
  }
  return encodeTeamMessage(m);
}

}  // namespace roost::world
