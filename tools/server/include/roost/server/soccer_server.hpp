#pragma once
// roost-server's TCP front: accepts agents, turns their frames into Simulation calls, steps the
// simulation in real time or in sync mode, sends each agent its perception, and writes the game log.
// All of it runs in the thread that calls run(); no client can block it.

#include <atomic>
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "roost/net/server.hpp"
#include "roost/protocol/action_codec.hpp"
#include "roost/protocol/perception_codec.hpp"
#include "roost/server/game_log.hpp"
#include "roost/server/match_summary.hpp"
#include "roost/server/monitor_scene.hpp"
#include "roost/server/options.hpp"
#include "roost/server/phase_times.hpp"
#include "roost/server/trainer_command.hpp"
#include "roost/sim/referee.hpp"
#include "roost/sim/simulation.hpp"

namespace spdlog {
class logger;
}

namespace roost::server {

class SoccerServer {
 public:
  // Opens the listening socket and the game log; throws std::runtime_error with the reason when either
  // fails.
  explicit SoccerServer(ServerOptions options);
  ~SoccerServer();

  std::uint16_t port() const;
  std::uint16_t monitorPort() const;  // 0 when the monitor port is off
  sim::Simulation& simulation() { return sim_; }

  // Serves until stop() is called, or --stop-after is reached. Returns the process exit status.
  int run();
  // Safe to call from a signal handler or another thread: run() returns at the next poll.
  void stop() { stopRequested_.store(true); }

 private:
  // kAwaitInit: (scene) taken, answered at once with a perception without a robot (no step); kJoining:
  // (init) accepted, the robot enters the world at the start of the next step, with the others of that
  // cycle in (side, unum) order; kPlaying: the robot is in the world. So neither the robots' order in the
  // world nor their random streams depend on connection order (docs/sim.md, determinism).
  enum class Stage { kAwaitScene, kAwaitInit, kJoining, kPlaying };
  struct Session {
    net::ConnectionId connection = 0;
    std::string peer;
    Stage stage = Stage::kAwaitScene;
    std::optional<sim::AgentId> agent;  // the robot, once in the world (kPlaying)
    protocol::Action pending;           // joint velocities, beam and say sent before the robot exists
    std::optional<std::string> say;     // this cycle's, said just before the step in (side, unum) order
    int robotType = 0;
    int unum = 0;
    protocol::Side side = protocol::Side::kUnknown;
    std::string team;
    bool synced = false;
    bool perceived = false;  // this cycle's perception is written (its island may be stepped after it)
    std::chrono::steady_clock::time_point lastHeard;
    // The referee's mode start cycle when a refused beam was last logged: one log event per play mode.
    std::optional<std::uint64_t> beamRefusedInMode;
  };

  struct MonitorSession {
    std::string peer;
    MonitorStream stream;
    bool lockstep = false;  // sent (syn): sync mode waits for its (syn) after each frame it is sent
    bool synced = true;
    std::chrono::steady_clock::time_point waitingSince{};
  };

  void handleNetwork(std::chrono::milliseconds timeout);
  void handleMonitorFrame(net::ConnectionId id, const std::string& payload);
  // Lockstep monitors (sync mode) that have not answered their last frame; silent ones are let go.
  bool monitorsHoldTheStep();
  void applyTrainerCommand(net::ConnectionId id, const TrainerCommand& command);
  Session* findPlayer(protocol::Side side, int unum);
  // The agent a (select|kill|repos ...) command names, or the selected one; nullptr (and a warning) if none.
  Session* trainerTarget(net::ConnectionId monitor, const AgentRef& ref, const char* command);
  void selectNext();
  // The scene to every monitor, or only to a new one.
  void sendToMonitors(std::optional<net::ConnectionId> only = std::nullopt);
  void handleFrame(Session& session, const std::string& payload);
  void handleScene(Session& session, const protocol::SceneRequest& scene);
  void handleInit(Session& session, const protocol::InitRequest& init);
  // Joint velocities, say and beam of one frame for a robot in the world.
  void applyAction(Session& session, const protocol::Action& action);
  // The robots of the agents that sent (init) since the last step, in (side, unum) order, with what they
  // asked for meanwhile; then every say of the cycle in that order.
  void enterJoiningRobots();
  void sayInOrder();
  void sendWithoutBody(Session& session);
  // Sessions in the given stage, by side then uniform number.
  std::vector<Session*> inPlayerOrder(Stage stage);
  void dropSession(net::ConnectionId id, const std::string& reason);
  void refuse(Session& session, const std::string& reason);
  bool everyAgentSynced() const;
  void dropSilentAgents();
  void stepAndSend();
  // Sync mode: the next step prepared (Simulation::prepareStep) when nothing that moves a body can come
  // before it: no beam allowed in the play mode, no robot about to join, no lockstep monitor. Until the
  // step, what would move, add or remove a body waits for the step to be over (runDeferred).
  void prepareNextStep();
  // What arrived while a step was prepared: robots of agents that left, new monitors' first scene, monitor
  // commands; applied just after the step, as if they had come after it.
  void runDeferred();
  void recordCycle();  // the game log line and the match summary of the cycle just stepped
  bool stopTimeReached() const;
  bool anyAgent() const;  // a session that has sent (scene)
  int playersJoined() const;
  std::string describe(const Session& session) const;

  ServerOptions options_;
  std::shared_ptr<spdlog::logger> log_;
  net::Server net_;
  sim::Simulation sim_;
  sim::Referee referee_;
  GameLog gameLog_;
  MatchSummary summary_;
  protocol::ActionParser actionParser_;
  protocol::Action action_;
  std::string outgoing_;
  std::map<net::ConnectionId, Session> sessions_;
  std::map<net::ConnectionId, MonitorSession> monitors_;
  std::optional<net::ListenerId> monitorListener_;
  std::optional<net::ConnectionId> selected_;  // the trainer's (select ...)
  MonitorFrame monitorFrame_;
  std::vector<std::string> pendingEvents_;
  std::vector<std::string> beamEvents_;  // refused beams of this cycle, sorted into the log
  std::uint64_t overlappedSteps_ = 0;    // steps prepared (Simulation::prepareStep) and their batches
  std::uint64_t overlapBatches_ = 0;
  double stepSeconds_ = 0;  // wall time in Simulation::step
  PhaseTimes phases_;       // --phase-times, from the first step on
  std::uint64_t phasesFromCycle_ = 0;
  std::vector<sim::AgentId> deferredRemovals_;
  std::vector<net::ConnectionId> deferredMonitorScenes_;
  std::vector<std::pair<net::ConnectionId, std::string>> deferredMonitorFrames_;
  bool gameOverQuit_ = false;
  std::chrono::steady_clock::time_point lastStep_;
  std::atomic<bool> stopRequested_{false};
};

}  // namespace roost::server
