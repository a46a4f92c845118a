#pragma once
// The in-process soccer simulation: an ODE world with rcssserver3d's physics, the field, the ball and any
// number of Nao built from the robot model. No sockets: roost-server is a thin TCP front over this class,
// the trainer and the tests drive it directly.
//
// One step() is one 20 ms cycle: the stored joint velocities are applied, then exactly one dWorldStep.
// Same seed and same calls in the same order give bit-identical states.
//
// Not thread-safe: one thread drives one Simulation (several Simulations in several threads are fine).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "roost/protocol/action.hpp"
#include "roost/protocol/perception.hpp"
#include "roost/robot/body.hpp"
#include "roost/robot/joints.hpp"
#include "roost/sim/game_status.hpp"
#include "roost/sim/sim_config.hpp"

namespace roost::sim {

using AgentId = std::uint32_t;

// Where an agent is, in field coordinates (metres; quaternion w, x, y, z of the torso).
struct AgentTruth {
  AgentId id = 0;
  int robotType = 0;
  int unum = 0;  // 0 until setTeam
  protocol::Side side = protocol::Side::kUnknown;
  std::string team;
  Eigen::Vector3d torsoPosition = Eigen::Vector3d::Zero();
  Eigen::Quaterniond torsoOrientation = Eigen::Quaterniond::Identity();
};

class Simulation {
 public:
  explicit Simulation(SimConfig config = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const SimConfig& config() const;

  // --- agents -----------------------------------------------------------------------------------------
  // A new Nao of type 0-4 (std::invalid_argument otherwise), standing at a spawn point of its own off the
  // pitch until it beams. Ids are never reused.
  AgentId addAgent(int robotType = 0);
  // A player of a team, as addAgent then setTeam, except that its spawn point and its random stream (beam
  // and vision noise, camera calibration) are keyed by (side, unum) and the seed instead of by its id, so
  // they do not depend on the order players are added in. roost-server adds players this way, in (side,
  // unum) order (docs/sim.md, determinism). std::invalid_argument for a type outside 0-4, a side kUnknown
  // or unum < 1.
  AgentId addPlayer(int robotType, int unum, protocol::Side side, const std::string& teamName);
  void removeAgent(AgentId id);
  bool hasAgent(AgentId id) const;
  std::vector<AgentId> agents() const;  // in the order they were added

  // Team membership, as (init (unum N)(teamname T)) gives it; the side is decided by the caller (the
  // first team to connect plays left). The next perceive() carries unum and side in GS, once.
  void setTeam(AgentId id, int unum, protocol::Side side, const std::string& teamName);

  // (beam X Y ROT) in the team's own frame: mirrored for the right team, X clamped to [-15, 0], Y to
  // [-10, 10], then uniform noise (when SimConfig::beamNoise). The torso goes to z 0.4, upright, facing
  // ROT degrees (0 = towards the opponent goal); the joint angles are kept and all velocities reset.
  // Returns false (and does nothing) when the play mode does not allow beaming or the agent has no side.
  bool beam(AgentId id, double x, double y, double rotDeg);

  // Trainer move in field coordinates: no rules, no clamping, no noise. yawDeg is the direction the robot
  // faces (0 = +x). The joint angles are kept and all velocities reset. std::invalid_argument when not
  // finite.
  void place(AgentId id, const Eigen::Vector3d& torsoPosition, double yawDeg);

  // The referee moving a player: the whole robot shifted so the torso centre is at torsoPosition, its
  // orientation and joint angles kept, all velocities reset. std::invalid_argument when not finite.
  void move(AgentId id, const Eigen::Vector3d& torsoPosition);
  // The height of the robot's lowest point (bottom of its colliders), for placing it on the ground.
  double lowestPointZ(AgentId id) const;

  // Teleport the limbs to the given joint angles (radians, clamped to the limits) around the current
  // torso pose, with zero velocities. For tests and the trainer; agents cannot do this.
  // std::invalid_argument (naming the joint) for an angle that is not finite.
  void setPosture(AgentId id, const robot::JointArray& angles);

  // Hinge target velocities (rad/s), kept until changed, clamped to each joint's maximum speed; entries
  // that are empty, not finite, or joints the type lacks are ignored.
  void setJointVelocities(AgentId id, const protocol::Action& action);
  void setJointVelocity(AgentId id, robot::JointId joint, double velocity);

  // (say MSG): heard in the perceptions after the next step by every agent within 50 m (the speaker as
  // "self"); each listener gets at most one teammate's and one opponent's message per cycle (the earliest
  // said). Returns false and drops it unless it is 1-20 printable ASCII characters without space and
  // parentheses, or the agent has no team.
  bool say(AgentId id, const std::string& message);
  static bool validSayMessage(const std::string& message);

  // --- time -------------------------------------------------------------------------------------------
  // One 20 ms cycle.
  void step();

  // The overlapped step (docs/sim.md): the next step() cut up so that the islands of robots whose agents
  // have answered are stepped on a thread of the simulation while other agents still think, with the same
  // bits as a step() without it.
  // prepareStep(): the part of the next step that depends only on the state now: drag, the collision pass
  // and its contact joints, and the grouping of robots and ball into ODE's islands (connected through
  // contacts). An island without robots may be stepped at once.
  // Between prepareStep() and step(), the caller must not call what moves, adds or removes a body (add,
  // remove, place, move, setPosture, setBall, a beam that is allowed, stepPhysicsOnly: std::logic_error)
  // nor read the world (truth, partPose, jointAngles, selfCollisions, ...): islands are being stepped on
  // the batch thread. perceive(id) is allowed until readyToStep(id) (std::logic_error after it) and gives
  // what it gives before prepareStep (what the cameras see was gathered by prepareStep); so the
  // perceptions can go out while the first islands are stepped. say() takes the head position from before
  // the step, as without it. The first readyToStep also lets the islands without robots go.
  // readyToStep(id): the agent's joint velocities for this step are final (its motors are set now; later
  // setJointVelocities count from the next step); its island is stepped as soon as all its robots are
  // ready. A no-op when no step is prepared.
  // step(): every robot not ready is made ready, the rest is stepped, then the step ends as usual.
  void prepareStep();
  void readyToStep(AgentId id);
  bool stepPrepared() const;
  // dWorldStep calls the last prepared step took (1: everything in one batch); 0 before any.
  int lastStepBatches() const;
  std::uint64_t cycle() const;
  double time() const;  // startTime + cycle * 0.02

  // --- perception -------------------------------------------------------------------------------------
  // What the agent's perceptors report after the last step: time, GS, GYR, ACC, HJ, FRP, and See on every
  // visionInterval-th cycle. GS carries unum and side the first time after setTeam.
  protocol::Perception perceive(AgentId id);
  // What an agent whose robot is not in the world yet (it has sent (scene), not yet (init)) is told: time
  // and GS as perceive() gives them (without unum and side), every hinge of the type at 0 deg, GYR 0 and
  // ACC +9.81 on z, no FRP, no See. roost-server answers (scene) with it at once, without a step.
  protocol::Perception perceiveWithoutBody(int robotType) const;

  // --- ground truth (for the game log, the referee, tests) --------------------------------------------
  AgentTruth truth(AgentId id) const;
  Eigen::Isometry3d partPose(AgentId id, robot::BodyPartId part) const;  // field coordinates
  robot::JointArray jointAngles(AgentId id) const;                       // radians
  // Pairs of the agent's own parts that touch without being neighbours (the self-collision foul); the
  // physics lets them pass through each other.
  // minDepth: only overlaps at least this deep count (the referee uses rcssserver3d's
  // SelfCollisionsTolerance); 0: any touch.
  std::vector<std::pair<robot::BodyPartId, robot::BodyPartId>> selfCollisions(AgentId id,
                                                                              double minDepth = 0) const;
  Eigen::Vector3d torsoLinearVelocity(AgentId id) const;
  Eigen::Vector3d ballPosition() const;
  Eigen::Vector3d ballVelocity() const;
  // std::invalid_argument when not finite.
  void setBall(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());

  // The agent that last touched the ball and the cycle (cycle() after that step) when it did.
  struct BallTouch {
    AgentId agent = 0;
    protocol::Side side = protocol::Side::kUnknown;
    std::uint64_t cycle = 0;
  };
  std::optional<BallTouch> lastBallTouch() const;

  // Pairs of different robots whose parts touched in the last step, each pair once, with a contact point
  // (field coordinates).
  struct RobotContact {
    AgentId a = 0, b = 0;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
  };
  std::vector<RobotContact> robotContacts() const;

  // The referee's self-collision penalty: these joints hold still (target velocity 0, whatever the agent
  // asks) for the next `seconds`.
  void freezeJoints(AgentId id, const std::vector<robot::JointId>& joints, double seconds);
  bool jointFrozen(AgentId id, robot::JointId joint) const;

  // --- game state -------------------------------------------------------------------------------------
  GameStatus& game();
  const GameStatus& game() const;

  // --- for benchmarks ---------------------------------------------------------------------------------
  // Only collision detection and dWorldStep on the same world: no motors, drag, perception or bookkeeping.
  void stepPhysicsOnly();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace roost::sim
