#pragma once
// The state behind Simulation, shared by its source files (simulation.cpp: agents, actions, stepping;
// simulation_world.cpp: the ODE world; simulation_perception.cpp: the perceptors).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <ode/ode.h>
#include <Eigen/Geometry>

#include "contacts.hpp"
#include "geom_tag.hpp"
#include "island_batches.hpp"
#include "island_stepper.hpp"
#include "nao_body.hpp"
#include "roost/sim/physics.hpp"
#include "roost/sim/rng.hpp"
#include "roost/sim/simulation.hpp"
#include "roost/sim/vision.hpp"

namespace roost::sim {

inline constexpr double kBeamHeight = 0.4;      // rcssserver3d puts the torso here on a beam
inline constexpr double kBeamNoiseXY = 0.05;    // m, uniform
inline constexpr double kBeamNoiseRotDeg = 10;  // uniform
inline constexpr double kHearRange = 50;
inline constexpr std::size_t kMaxSayLength = 20;

struct Utterance {
  AgentId speaker;
  protocol::Side side;
  std::string team;
  std::string message;
  double gameTime;
  Eigen::Vector3d position;
};

struct AgentState {
  // stream: the agent's random stream (Rng::derive with the seed).
  AgentState(AgentId agentId, int type, std::unique_ptr<NaoBody> naoBody, std::uint64_t seed,
             std::uint64_t stream)
      : id(agentId), robotType(type), body(std::move(naoBody)), rng(Rng::derive(seed, stream)) {}

  AgentId id;
  int robotType;
  std::unique_ptr<NaoBody> body;
  robot::JointArray targetVelocity{};
  std::array<std::uint64_t, robot::kMaxJointCount> frozenUntil{};  // cycle; the referee's penalty
  int unum = 0;
  protocol::Side side = protocol::Side::kUnknown;
  std::string team;
  bool identityPending = false;
  Eigen::Vector3d previousTorsoVelocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d(0, 0, -physics::kGravity);  // world frame, minus gravity
  Rng rng;
  Eigen::Vector3d cameraOffset = Eigen::Vector3d::Zero();  // fixed calibration error, uniform +-0.005 m
  // The overlapped step (Simulation::prepareStep): motors set for it; the head before it (for say).
  bool readyToStep = false;
  std::optional<Eigen::Vector3d> headBeforeStep;
};

// Torso pose of a robot standing upright at position, facing yawDeg in the field (0 = +x).
Eigen::Isometry3d uprightPose(const Eigen::Vector3d& position, double yawDeg);
// A spawn point off the pitch of its own for every agent (slot: its id, or playerSlot()).
Eigen::Vector3d spawnPoint(AgentId slot);
// Spawn slot and random stream of a player, from its side and uniform number alone.
std::uint32_t playerSlot(protocol::Side side, int unum);
std::uint64_t playerStream(protocol::Side side, int unum);

struct Simulation::Impl {
  explicit Impl(const SimConfig& c);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void addGoal(double sign);
  // Collision and one dWorldStep; the same bits whatever config.threads is.
  void stepPhysics();
  // The fixed order of the top-level geoms, then this step's contact joints.
  void collide();
  // The hinge motors of one robot for the next step: its target velocities, 0 where frozen.
  // The ball's rolling drag, added to its force accumulator before a step.
  void applyBallDrag();
  void applyMotors(AgentState& a);
  // Throws std::logic_error between prepareStep and step (what would move, add or remove a body).
  void requireNotPrepared(const char* call) const;
  // A new robot at the spawn point of slot with the random stream given (addAgent, addPlayer).
  AgentId add(int robotType, std::uint32_t slot, std::uint64_t stream);
  AgentState& agent(AgentId id);
  const AgentState& agent(AgentId id) const { return const_cast<Impl*>(this)->agent(id); }

  std::vector<protocol::HeardMessage> hear(const AgentState& listener) const;
  protocol::Vision vision(AgentState& observer);
  // Fills visible (what every camera could see) for the state now, unless it is up to date.
  void gatherVisible();

  SimConfig config;
  dWorldID world;
  dSpaceID space;
  dGeomID ground;
  dBodyID ball;
  dGeomID ballGeom;
  std::vector<dGeomID> goalGeoms;
  GeomTag groundTag, ballTag, goalTag;
  std::unique_ptr<ContactStep> contacts;
  std::unique_ptr<IslandStepper> stepper;  // dWorldStep, on ODE island threads when config.threads > 1
  // The overlapped step: its batch thread (made at the first prepareStep), the island of each agents[]
  // entry and the robots of each island not ready yet.
  std::unique_ptr<IslandBatches> batches;
  bool prepared = false;
  std::vector<std::size_t> islandOf;
  std::vector<int> unready;
  bool ballAloneReleased = false;
  // Which agents[] entry (agents.size() for the ball) owns each body, and the bodies of each: they change
  // only when a robot joins or leaves, so prepareStep rebuilds them only when the agents' ids differ from
  // bodyMapAgents.
  std::vector<AgentId> bodyMapAgents;
  std::unordered_map<dBodyID, std::size_t> bodyOwner;
  std::vector<std::vector<dBodyID>> bodiesOfOwner;
  void updateBodyMap();
  std::vector<std::unique_ptr<AgentState>> agents;
  AgentId nextId = 0;
  std::uint64_t cycle = 0;
  GameStatus game;
  std::optional<BallTouch> lastTouch;
  std::vector<RobotContact> robotContacts;  // of the last step
  std::vector<Utterance> said;              // this cycle, heard after the next step
  std::vector<Utterance> heard;             // said in the cycle before the last step

  // What every camera could see (VisibleWorld, built once for all observers of a state): rebuilt when
  // version, bumped by every call that moves, adds or removes something, has changed.
  std::uint64_t version = 0;
  std::optional<std::uint64_t> visibleVersion;
  VisibleWorld visible;
  std::vector<AgentId> visibleIds;  // the agent of each visible.robots entry
};

}  // namespace roost::sim
