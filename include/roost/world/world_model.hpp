#pragma once
// The world model: the only reader of protocol::Perception (heard messages included). Each cycle the agent
// calls
//   world.addOdometry(motionOdometry);   // optional, whenever the motion layer has some
//   auto report = world.update(perception);
//   ... behaviors read world ...
//   if (sending a beam) world.notifyBeam(x, y, rotDeg);
//   if (time to talk) action.say = world.sayMessage();
// update() never throws: a value that is malformed or physically impossible is skipped and described in
// report.rejected (perceptor, value, allowed range), and the filters stay untouched by it.

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "roost/protocol/perception.hpp"
#include "roost/world/ball_tracker.hpp"
#include "roost/world/body_state.hpp"
#include "roost/world/fall_odometry.hpp"
#include "roost/world/field.hpp"
#include "roost/world/naive_localizer.hpp"
#include "roost/world/odometry.hpp"
#include "roost/world/perception_check.hpp"
#include "roost/world/player_tracker.hpp"
#include "roost/world/self_localizer.hpp"
#include "roost/world/sightings.hpp"
#include "roost/world/team_message.hpp"

namespace roost::world {

struct WorldModelConfig {
  std::string teamName;  // our team; learned from (hear TEAM T self ...) when left empty
  int unum = 0;          // taken from GS when 0
  protocol::Side side = protocol::Side::kUnknown;  // taken from GS
  BodyState::Params body;
  SelfLocalizer::Params localizer;
  BallTracker::Params ball;
  PlayerTracker::Params players;
  PerceptionLimits limits;
  double cycle = 0.02;                 // s, assumed when a message has no time
  double torsoHeight = 0.385;          // m, standing; for heights of seen things above the ground
  double heardBallWhenOwnOlder = 1.0;  // s: a teammate's ball is fused only when ours is older than this
  double fallenHeadHeight = 0.25;      // m: a seen head below this belongs to a fallen player
  // While the fall detector says falling or fallen: measurement sigmas times these, and extra process noise
  // per cycle (m, rad) for the torso's motion that no odometry reports.
  double fallingVisionNoiseScale = 3.0, fallenVisionNoiseScale = 2.0;
  double fallingPositionNoise = 0.03, fallenPositionNoise = 0.01, fallHeadingNoise = 0.03;
  double leanOdometryFromDeg = 10;  // upright but leaning more: FallOdometry is kept for a fall to come
};

// A message of our team, decoded, heard in an update() at server time `time`.
struct HeardTeamMessage {
  TeamMessage message;
  double time = 0;    // s, server time of the cycle it was heard in
  bool self = false;  // our own say, coming back to us
};

struct UpdateReport {
  std::vector<std::string> rejected;  // one line per skipped value
  bool vision = false;                // this message carried a See
  SelfLocalizer::VisionResult localization;
};

class WorldModel {
 public:
  WorldModel() : WorldModel(WorldModelConfig{}) {}
  explicit WorldModel(WorldModelConfig config);

  const UpdateReport& update(const protocol::Perception& perception);
  // The motion layer's odometry since the previous update(); several reports in one cycle add up.
  void addOdometry(const Odometry& odometry);
  // The agent sent (beam X Y ROT): own-frame metres and degrees. The server adds +-0.05 m, +-10 deg, and
  // places the robot upright: the body's orientation and fall state start again from upright.
  void notifyBeam(double x, double y, double rotDeg);
  // Our position and ball for (say ...).
  std::string sayMessage() const;

  // Time and game.
  double time() const { return time_; }  // server time, s
  std::optional<double> gameTime() const { return gameTime_; }
  std::optional<protocol::PlayMode> playMode() const { return playMode_; }
  protocol::Side side() const { return field_.side(); }  // left until GS names the side
  bool sideKnown() const { return sideKnown_; }
  int unum() const { return unum_; }
  const std::string& teamName() const { return teamName_; }
  const Field& field() const { return field_; }

  // Own body.
  const BodyState& body() const { return body_; }
  // The latest accepted GYR and ACC readings, as the server sent them (deg/s, m/s^2, torso frame).
  const Eigen::Vector3d& gyroDegPerSec() const { return gyroDegPerSec_; }
  const Eigen::Vector3d& acceleration() const { return acceleration_; }
  bool fallen() const { return body_.fall().fallen(); }

  // Self.
  const SelfLocalizer& self() const { return localizer_; }
  const Pose2& pose() const { return localizer_.pose(); }
  const NaiveLocalizer& naive() const { return naive_; }

  // Ball: the filter in the field frame, and the latest direct sighting in the egocentric frame.
  const BallTracker& ball() const { return ball_; }
  std::optional<double> ballLastSeen() const { return ballLastSeen_; }
  const std::optional<Eigen::Vector3d>& ballSeenEgo() const { return ballSeenEgo_; }
  Eigen::Vector2d ballRelative() const { return pose().toLocal(ball_.position()); }

  const PlayerTracker& players() const { return players_; }

  // Team talk. Our team's messages heard in the latest update(), in the order heard, our own included
  // (every teammate hears the same, which the strategy's shared board relies on); the other team's talk and
  // messages that do not decode are not here (the latter are in the report).
  const std::vector<HeardTeamMessage>& teamMessages() const { return teamMessages_; }
  // The latest message teammate `unum` said (1..PlayerTracker::kMaxId, not our own), nullptr before any.
  const HeardTeamMessage* lastHeardFrom(int unum) const;
  const UpdateReport& lastReport() const { return report_; }
  const WorldModelConfig& config() const { return config_; }

 private:
  void reject(std::string line) { report_.rejected.push_back(std::move(line)); }
  double advanceTime(const protocol::Perception& p);
  void readGameState(const protocol::GameState& gs);
  void readBody(const protocol::Perception& p, double dt);
  void readFallOdometry();
  void predict(double dt);
  void readVision(const protocol::Vision& vision);
  // The localizer restarted away from `before`: the ball and players seen since the pose was last confirmed
  // move with it.
  void carryAlong(const Pose2& before);
  void readBall(const protocol::Vision& vision);
  void readPlayers(const protocol::Vision& vision);
  void readHear(const protocol::HeardMessage& heard);
  // Field position and covariance of an egocentric ground vector, including the pose's own uncertainty.
  Eigen::Matrix2d fieldCovariance(const Eigen::Vector2d& local) const;

  WorldModelConfig config_;
  std::string teamName_;
  int unum_ = 0;
  Field field_;
  BodyState body_;
  FallOdometry fallOdometry_;
  Eigen::Vector2d lean_ = Eigen::Vector2d::Zero();  // FallOdometry while upright and leaning
  SelfLocalizer localizer_;
  NaiveLocalizer naive_;
  BallTracker ball_;
  PlayerTracker players_;

  double time_ = 0;
  bool haveTime_ = false;
  bool sideKnown_ = false;
  Eigen::Vector3d gyroDegPerSec_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_{0, 0, 9.81};
  std::optional<double> gameTime_;
  std::optional<protocol::PlayMode> playMode_;
  std::optional<double> ballLastSeen_;
  // Time of the latest vision frame whose landmarks agreed with the pose (or that restarted it).
  double poseConfirmedAt_ = -std::numeric_limits<double>::infinity();
  std::optional<Eigen::Vector3d> ballSeenEgo_;
  std::optional<Odometry> odometry_;

  UpdateReport report_;
  std::vector<HeardTeamMessage> teamMessages_;
  std::array<std::optional<HeardTeamMessage>, PlayerTracker::kMaxId + 1> lastHeard_;  // by uniform number
  std::vector<LandmarkSighting> landmarks_;                                           // reused every frame
  std::vector<LineSighting> lines_;
};

}  // namespace roost::world
