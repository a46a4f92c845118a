// The soccer trees end to end, with real processes (roost-server in sync mode, real roost-agents playing
// conf/agent.xml's classes): the kick-off until the first touch, a goal from a set position against an
// empty goal, and a kick-in taken by us and kept clear of when it is theirs. The trainer (monitor port)
// places ball and robots and sets the play mode. Few players and short simulated times keep them fast.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "match_fixture.hpp"
#include "roost/net/connection.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;

class SoccerTest : public MatchFixture {
 protected:
  // The server, and a trainer connected in lockstep with it before any agent joins ((syn), docs/monitor.md:
  // the server steps past each frame it sends the trainer only after the trainer's next (syn)), so that
  // the trainer's commands land in the same cycle every run, however loaded the machine is.
  void startTrainedServer(const std::vector<std::string>& args) {
    startServer(args);
    auto conn = net::Connection::connect("127.0.0.1", static_cast<std::uint16_t>(monitorPort_), 5s);
    ASSERT_TRUE(conn) << conn.error();
    trainer_.emplace(std::move(*conn));
    ASSERT_TRUE(trainer_->sendFrame("(syn)").ok());
  }

  // Reads scene frames (answering each with (syn)) until every one of `robots` joined (the scene names
  // each robot's material, e.g. "matNum9 matLeft") and 2 s more, then sends `commands` and lets the server
  // go on alone. Needs startTrainedServer with --monitor-interval 5. With `later`, those commands follow
  // `laterFrames` frames (of 0.1 s) after the first ones.
  void train(const std::vector<std::string>& robots, const std::string& commands,
             const std::string& later = "", int laterFrames = 0) {
    ASSERT_TRUE(trainer_) << "startTrainedServer first";
    net::Connection& conn = *trainer_;
    const auto next = [&conn](const std::string& reply) {
      auto r = conn.receiveFrame(30s);
      EXPECT_TRUE(r.ok()) << r.reason;
      EXPECT_TRUE(conn.sendFrame(reply).ok());
      return r;
    };
    const auto deadline = std::chrono::steady_clock::now() + 120s;
    std::size_t seen = 0;
    while (seen < robots.size() && std::chrono::steady_clock::now() < deadline) {
      auto r = next("(syn)");
      ASSERT_TRUE(r.ok()) << r.reason;
      seen = 0;
      for (const auto& robot : robots)
        seen += r.payload.find(robot) != std::string::npos ? 1 : 0;
    }
    ASSERT_EQ(seen, robots.size()) << "not every robot joined";
    // 2 s more (20 frames of 5 cycles): the agents have beamed before the trainer moves them.
    for (int i = 0; i < 19; ++i)
      ASSERT_TRUE(next("(syn)").ok());
    ASSERT_TRUE(next(commands + "(syn)").ok());
    if (!later.empty()) {
      for (int i = 0; i < laterFrames; ++i)
        ASSERT_TRUE(next("(syn)").ok());
      ASSERT_TRUE(next(later + "(syn)").ok());
    }
    // One more frame: the commands were applied on the cycle before it. Closing ends the lockstep.
    ASSERT_TRUE(conn.receiveFrame(30s).ok());
    trainer_.reset();
  }

  std::optional<net::Connection> trainer_;

  static double ballDistanceFrom(const nlohmann::json& cycle, double x, double y) {
    return std::hypot(cycle["ball"][0].get<double>() - x, cycle["ball"][1].get<double>() - y);
  }
};

// The kick-off as the game log shows it: when it became KickOff_Left, when the ball first left the centre
// spot (> 0.1 m), whether PlayOn followed, and the referee's kick-off fouls (the taker touching the ball
// again, or for longer than the 0.1 s that count as one touch, before anybody else has).
struct KickOffLog {
  std::optional<double> kickOff, touch;
  double farthest = 0;  // m: the ball's largest distance from the centre spot
  bool playOn = false;
  std::vector<std::string> fouls;
};

KickOffLog readKickOff(const std::vector<nlohmann::json>& log) {
  KickOffLog k;
  for (const auto& c : log) {
    const std::string mode = c["mode"];
    if (!k.kickOff && mode == "KickOff_Left") k.kickOff = c["t"].get<double>();
    const double ball = std::hypot(c["ball"][0].get<double>(), c["ball"][1].get<double>());
    if (k.kickOff && !k.touch && ball > 0.1) k.touch = c["t"].get<double>();
    k.farthest = std::max(k.farthest, ball);
    k.playOn = k.playOn || mode == "PlayOn";
    for (const auto& e : c.value("events", nlohmann::json::array()))
      if (e.get<std::string>().find("kick_off") != std::string::npos)
        k.fouls.push_back("at " + c["t"].dump() + ": " + e.get<std::string>());
  }
  return k;
}

// Our kick-off was one clean touch: there was one, the ball left the centre spot (within `touchWithin` s
// of the kick-off when given: 15 s is before the referee drops the ball), the kick moved it more than 1 m
// (when `kicked`), and the referee saw no kick-off foul.
void expectOneCleanTouch(const KickOffLog& k, std::optional<double> touchWithin = 15.0, bool kicked = true) {
  ASSERT_TRUE(k.kickOff) << "no kick-off";
  ASSERT_TRUE(k.touch) << "the ball never left the centre spot";
  if (touchWithin) {
    EXPECT_LT(*k.touch - *k.kickOff, *touchWithin);
  }
  if (kicked) {
    EXPECT_GT(k.farthest, 1.0) << "the kick hardly moved the ball";
  }
  EXPECT_TRUE(k.fouls.empty()) << k.fouls.front();
}

TEST_F(SoccerTest, KickOffUntilTheFirstTouch) {
  // Left: the attacker #9 (home -0.7, 0) kicks off; right: the keeper #1 in its goal.
  startServer(
      {"--sync", "--stop-after", "40", "--seed", "3", "--kickoff-after", "1", "--wait-for-players", "2"});
  startAgent("Roost", 9);
  waitForJoin("Roost", 9);  // the first team to join plays left and kicks off
  startAgent("Other", 1);
  ASSERT_EQ(waitForServer(), 0);
  const auto log = readLog();
  ASSERT_FALSE(log.empty());
  const KickOffLog k = readKickOff(log);
  ASSERT_TRUE(k.kickOff) << "no kick-off";
  ASSERT_TRUE(k.touch) << "the ball never left the centre spot";
  EXPECT_LT(*k.touch - *k.kickOff, 30.0);
  EXPECT_TRUE(k.playOn);
}

// The kick-off rule: the taker may not touch the ball again (nor keep touching it past 0.1 s) before
// another player has. The taker fine-steps to its kick spot (go_to_ball fine="0.15"), stands, kicks once
// (the ball goes ~3 m) and then keeps off the ball (kick_off_hold); nobody else comes to the ball here, so
// any second touch in the 40 s would be the foul.
TEST_F(SoccerTest, KickOffIsOneCleanTouch) {
  startServer(
      {"--sync", "--stop-after", "40", "--seed", "3", "--kickoff-after", "1", "--wait-for-players", "2"});
  startAgent("Roost", 9);
  waitForJoin("Roost", 9);
  startAgent("Other", 1);
  ASSERT_EQ(waitForServer(), 0);
  expectOneCleanTouch(readKickOff(readLog()));
}

// Our kick-off after a goal against us (session 4's full matches had two later kick-offs of ours end in
// the kick-off foul): the trainer rolls the ball into our goal, the referee gives Goal_Right, our attacker
// beams home in the goal pause, and our kick-off that follows is one clean touch.
TEST_F(SoccerTest, OurKickOffAfterAGoalAgainstUsIsOneCleanTouch) {
  startTrainedServer({"--sync", "--stop-after", "45", "--seed", "12", "--monitor-interval", "5"});
  startAgent("Roost", 9);
  train({"matNum9 matLeft"}, "(playMode PlayOn)(ball (pos -15.2 0 0.042))");
  ASSERT_EQ(waitForServer(), 0);
  const auto log = readLog();
  std::optional<double> goal;
  std::vector<nlohmann::json> afterGoal;
  for (const auto& c : log) {
    if (!goal && c["mode"] == "Goal_Right") goal = c["t"].get<double>();
    if (goal) afterGoal.push_back(c);
  }
  ASSERT_TRUE(goal) << "no goal against us";
  expectOneCleanTouch(readKickOff(afterGoal));
}

// A kick-off of ours that the taker has to walk to (after a kick-off foul of theirs nobody is beamed:
// session 4's seed 6, where the approach took over 10 s, the tree then pushed the ball on, and the push's
// second contact was the kick-off foul). Our attacker starts 3.5 m from the ball, turned away from it.
TEST_F(SoccerTest, AKickOffTakenFromAfarIsOneCleanTouch) {
  startTrainedServer({"--sync", "--stop-after", "45", "--seed", "13", "--monitor-interval", "5"});
  startAgent("Roost", 9);
  train({"matNum9 matLeft"}, "(agent (unum 9) (team Left) (move -3 -2 0.4 -150))(playMode KickOff_Left)");
  ASSERT_EQ(waitForServer(), 0);
  expectOneCleanTouch(readKickOff(readLog()), std::nullopt, false);  // the walk may outlast the 15 s
}

// Getting up from the back while play runs: roost-server's referee freezes a robot's limbs for 1 s when
// they overlap >= 4 cm (the self-collision foul, judged only in play), and getup_back's arm push did so
// every time: in session 4's full matches no robot of ours ever got up from its back. The attacker walks
// towards the ball; the trainer lifts it 0.9 m and lets go (it lands on its back, as in
// MotionTest.GetsUpAfterBeingDroppedWhileWalking, which runs in BeforeKickOff where nothing is judged).
TEST_F(SoccerTest, GetsUpFromTheBackWhilePlayRuns) {
  startTrainedServer({"--sync", "--stop-after", "25", "--seed", "14", "--monitor-interval", "5"});
  startAgent("Roost", 9);
  train({"matNum9 matLeft"},
        "(agent (unum 9) (team Left) (move -6 0 0.4 0))(ball (pos 3 0 0.042))(playMode PlayOn)",
        "(agent (unum 9) (team Left) (pos -5.5 0 0.9))", 30);
  ASSERT_EQ(waitForServer(), 0);
  std::optional<double> fellAt, upAt;
  double upSince = -1;
  std::vector<std::string> fouls;
  for (const auto& c : readLog()) {
    const double t = c["t"].get<double>();
    for (const auto& e : c.value("events", nlohmann::json::array()))
      if (e.get<std::string>().find("foul left 9") != std::string::npos)
        fouls.push_back(e.get<std::string>());
    for (const auto& a : c["agents"]) {
      if (a["team"] != "left" || a["unum"] != 9) continue;
      const double z = a["pos"][2].get<double>();
      if (!fellAt) {
        if (z < 0.2) fellAt = t;
        continue;
      }
      if (upAt) continue;
      if (z < 0.3) {
        upSince = -1;
        continue;
      }
      if (upSince < 0) upSince = t;
      if (t - upSince >= 1.0) upAt = upSince;
    }
  }
  ASSERT_TRUE(fellAt) << "the drop did not make the robot fall";
  ASSERT_TRUE(upAt) << "fell at " << *fellAt << " and never stood up for 1 s again (" << fouls.size()
                    << " fouls of #9, the first: " << (fouls.empty() ? "none" : fouls.front()) << ")";
  EXPECT_LT(*upAt - *fellAt, 10.0);
}

TEST_F(SoccerTest, AGoalFromASetPositionAgainstAnEmptyGoal) {
  startTrainedServer({"--sync", "--stop-after", "100", "--seed", "4", "--monitor-interval", "5"});
  startAgent("Roost", 9);
  // The attacker 1 m behind the ball, 2 m before the right goal, facing it; play on.
  train({"matNum9 matLeft"},
        "(agent (unum 9) (team Left) (move 12.0 0.1 0.4 0))(ball (pos 13.0 0 0.042))(playMode PlayOn)");
  ASSERT_EQ(waitForServer(), 0);
  const auto log = readLog();
  ASSERT_FALSE(log.empty());
  std::optional<double> goal;
  int scoreAtGoal = -1;
  for (const auto& c : log) {
    if (!goal && c["mode"] == "Goal_Left") {
      goal = c["t"].get<double>();
      scoreAtGoal = c["score"][0].get<int>();
    }
  }
  ASSERT_TRUE(goal) << "no goal within 100 s; ball at the end (" << log.back()["ball"][0] << ", "
                    << log.back()["ball"][1] << ")";
  EXPECT_EQ(scoreAtGoal, 1);  // the first goal counts once (the player may score again after the kick-off)
  EXPECT_EQ(log.back()["score"][1], 0);
}

TEST_F(SoccerTest, TheirKickInIsKeptClearOfThenTheBallIsPlayed) {
  startTrainedServer({"--sync", "--stop-after", "40", "--seed", "6", "--monitor-interval", "5"});
  startAgent("Roost", 6);  // midfielder, home (-6, 0)
  // Their kick-in, our player 2.9 m from the ball and the only one near it: it must not come closer than
  // the 2 m the rule asks (the referee would move it away) until the ball is dropped after 15 s (nobody of
  // theirs takes it); then it goes for the ball.
  train({"matNum6 matLeft"},
        "(agent (unum 6) (team Left) (move -4 -7 0.4 -90))(ball (pos -4 -9.9 0.042))(playMode KickIn_Right)");
  ASSERT_EQ(waitForServer(), 0);
  const auto log = readLog();
  ASSERT_FALSE(log.empty());
  std::optional<double> start, dropped;
  double closestInKickIn = 1e9, closestAfter = 1e9;
  for (const auto& c : log) {
    const std::string mode = c["mode"];
    if (!start && mode == "KickIn_Right") start = c["t"].get<double>();
    if (start && !dropped && mode == "PlayOn") dropped = c["t"].get<double>();
    for (const auto& e : c.value("events", nlohmann::json::array()))
      EXPECT_EQ(e.get<std::string>().find("foul left 6"), std::string::npos) << e;
    if (!start || c["agents"].empty()) continue;
    const auto& a = c["agents"][0];
    const double d = ballDistanceFrom(c, a["pos"][0].get<double>(), a["pos"][1].get<double>());
    (dropped ? closestAfter : closestInKickIn) = std::min(dropped ? closestAfter : closestInKickIn, d);
  }
  ASSERT_TRUE(start);
  ASSERT_TRUE(dropped) << "the ball was never dropped";
  EXPECT_GT(closestInKickIn, 2.0) << "came too near the ball during their kick-in";
  EXPECT_LT(closestAfter, 1.0) << "did not go for the ball in PlayOn";
}

TEST_F(SoccerTest, OurKickInIsTaken) {
  startTrainedServer({"--sync", "--stop-after", "30", "--seed", "8", "--monitor-interval", "5"});
  startAgent("Roost", 6);
  train(
      {"matNum6 matLeft"},
      "(agent (unum 6) (team Left) (move -5 -8.5 0.4 -90))(ball (pos -4 -9.9 0.042))(playMode KickIn_Left)");
  ASSERT_EQ(waitForServer(), 0);
  const auto log = readLog();
  std::optional<double> start, reached;
  for (const auto& c : log) {
    if (!start && c["mode"] == "KickIn_Left") start = c["t"].get<double>();
    if (!start || reached || c["agents"].empty()) continue;
    const auto& a = c["agents"][0];
    if (ballDistanceFrom(c, a["pos"][0].get<double>(), a["pos"][1].get<double>()) < 0.35)
      reached = c["t"].get<double>();
  }
  ASSERT_TRUE(start);
  ASSERT_TRUE(reached) << "our player never got to the ball of our kick-in";
  // Taken before the referee would drop the ball (15 s).
  EXPECT_LT(*reached - *start, 15.0);
}

// A restart as the game log shows it for our one player: when the mode began, when it ended (PlayOn by
// a touch, or the referee's drop after 15 s), how near our player came to the ball meanwhile and after,
// whether it was ever inside `box` meanwhile, whether it jumped (the referee moves a player that is too
// near), and our player's fouls meanwhile.
struct RestartLog {
  std::optional<double> start, end;
  double closestDuring = 1e9, closestAfter = 1e9;
  double ballFarthest = 0;  // m the ball got from where it was at the restart's start
  bool inBoxDuring = false, jumped = false;
  std::vector<std::string> fouls;
};

struct Box {
  double minX, maxX, minY, maxY;
};

RestartLog readRestart(const std::vector<nlohmann::json>& log, const std::string& mode, int unum,
                       std::optional<Box> box = std::nullopt) {
  RestartLog r;
  std::optional<std::pair<double, double>> last, ballAtStart;
  for (const auto& c : log) {
    const std::string m = c["mode"];
    const double t = c["t"].get<double>();
    if (!r.start && m == mode) r.start = t;
    if (r.start && !r.end && m != mode) r.end = t;
    if (!r.start) continue;
    for (const auto& e : c.value("events", nlohmann::json::array()))
      if (!r.end && e.get<std::string>().find("foul left " + std::to_string(unum)) != std::string::npos)
        r.fouls.push_back("at " + c["t"].dump() + ": " + e.get<std::string>());
    const double bx = c["ball"][0].get<double>(), by = c["ball"][1].get<double>();
    if (!ballAtStart) ballAtStart = {bx, by};
    r.ballFarthest = std::max(r.ballFarthest, std::hypot(bx - ballAtStart->first, by - ballAtStart->second));
    for (const auto& a : c["agents"]) {
      if (a["team"] != "left" || a["unum"] != unum) continue;
      const double x = a["pos"][0].get<double>(), y = a["pos"][1].get<double>();
      const double d = std::hypot(bx - x, by - y);
      if (!r.end) {
        r.closestDuring = std::min(r.closestDuring, d);
        if (box)
          r.inBoxDuring = r.inBoxDuring || (x > box->minX && x < box->maxX && y > box->minY && y < box->maxY);
        if (last && std::hypot(x - last->first, y - last->second) > 0.3) r.jumped = true;
      } else {
        r.closestAfter = std::min(r.closestAfter, d);
      }
      last = {x, y};
    }
  }
  return r;
}

// Our corner: the attacker near the corner spot plays the ball before the referee would drop it, on
// every one of eight server seeds (the seed changes the vision noise). Disabled in session 6 (3 of 8 seeds:
// dribbling towards the goal's centre from a ball 4 cm from the goal line put the approach spot on the line,
// reached by a slow sideways creep). Session 7: the dribble aims back in front of the goal from there
// (attackTarget), turns in place near its spot, goes round the ball 0.25 m wide instead of 0.35, and the
// skills turn at the gait's 0.9 rad/s standing instead of 0.24 (docs/soccer.md, session 7). About 5 s of
// the 14 are the localizer's: it takes that long to accept the trainer's move.
class SoccerCornerTest : public SoccerTest, public ::testing::WithParamInterface<int> {};

TEST_P(SoccerCornerTest, OurCornerIsTaken) {
  startTrainedServer(
      {"--sync", "--stop-after", "20", "--seed", std::to_string(GetParam()), "--monitor-interval", "5"});
  startAgent("Roost", 9);
  train({"matNum9 matLeft"},
        "(agent (unum 9) (team Left) (move 13 4 0.4 0))(ball (pos 14.96 5.5 0.042))(playMode "
        "corner_kick_left)");
  ASSERT_EQ(waitForServer(), 0);
  const RestartLog r = readRestart(readLog(), "corner_kick_left", 9);
  ASSERT_TRUE(r.start) << "no corner";
  ASSERT_TRUE(r.end) << "the corner never ended";
  EXPECT_LT(*r.end - *r.start, 14.0) << "not taken: the referee dropped the ball";
  EXPECT_TRUE(r.fouls.empty()) << r.fouls.front();
}

INSTANTIATE_TEST_SUITE_P(Seeds, SoccerCornerTest, ::testing::Range(1, 9));

// Their corner: our defender 2.9 m from the corner spot keeps the 2 m (the referee never has to move
// it) until the ball is dropped, then goes for the ball.
TEST_F(SoccerTest, TheirCornerIsKeptClearOf) {
  startTrainedServer({"--sync", "--stop-after", "45", "--seed", "10", "--monitor-interval", "5"});
  startAgent("Roost", 2, {"--type", "0"});  // defender, home (-10, -4); a type whose get-up works
  train({"matNum2 matLeft"},
        "(agent (unum 2) (team Left) (move -12.5 4 0.4 0))(ball (pos -14.96 5.5 0.042))"
        "(playMode corner_kick_right)");
  ASSERT_EQ(waitForServer(), 0);
  const RestartLog r = readRestart(readLog(), "corner_kick_right", 2);
  ASSERT_TRUE(r.start) << "no corner";
  ASSERT_TRUE(r.end) << "the ball was never dropped";
  EXPECT_GT(r.closestDuring, 2.0) << "came too near the ball during their corner";
  EXPECT_FALSE(r.jumped) << "the referee had to move our player";
  EXPECT_TRUE(r.fouls.empty()) << r.fouls.front();
  EXPECT_LT(r.closestAfter, 1.0) << "did not go for the ball in PlayOn";
}

// Our goal kick: the keeper behind the goal kick spot clears the ball out of the penalty area (the goal
// kick ends only then) before the referee would drop it.
TEST_F(SoccerTest, OurGoalKickIsTaken) {
  startTrainedServer({"--sync", "--stop-after", "30", "--seed", "11", "--monitor-interval", "5"});
  startAgent("Roost", 1);  // keeper, home (-14, 0); the goal kick spot is (-14, 0)
  train(
      {"matNum1 matLeft"},
      "(agent (unum 1) (team Left) (move -14.6 0.3 0.4 0))(ball (pos -14 0 0.042))(playMode goal_kick_left)");
  ASSERT_EQ(waitForServer(), 0);
  const RestartLog r = readRestart(readLog(), "goal_kick_left", 1);
  ASSERT_TRUE(r.start) << "no goal kick";
  ASSERT_TRUE(r.end) << "the goal kick never ended";
  EXPECT_LT(*r.end - *r.start, 14.0) << "not taken: the referee dropped the ball";
  EXPECT_GT(r.ballFarthest, 1.0);  // out of the penalty area (1.8 m deep), from 1 m before the goal line
  EXPECT_TRUE(r.fouls.empty()) << r.fouls.front();
}

// Their goal kick: our attacker 1.7 m from the ball, outside their penalty area, backs off to the 2 m and
// never enters the penalty area until the ball is dropped; then it goes for the ball.
TEST_F(SoccerTest, TheirGoalKickIsKeptClearOf) {
  startTrainedServer({"--sync", "--stop-after", "45", "--seed", "12", "--monitor-interval", "5"});
  startAgent("Roost", 9);
  train(
      {"matNum9 matLeft"},
      "(agent (unum 9) (team Left) (move 12.4 0.5 0.4 0))(ball (pos 14 0 0.042))(playMode goal_kick_right)");
  ASSERT_EQ(waitForServer(), 0);
  // Their penalty area: 1.8 m deep, 6 m wide.
  const RestartLog r = readRestart(readLog(), "goal_kick_right", 9, Box{13.2, 15.5, -3.0, 3.0});
  ASSERT_TRUE(r.start) << "no goal kick";
  ASSERT_TRUE(r.end) << "the ball was never dropped";
  EXPECT_FALSE(r.inBoxDuring) << "entered their penalty area during their goal kick";
  EXPECT_FALSE(r.jumped) << "the referee had to move our player";
  EXPECT_TRUE(r.fouls.empty()) << r.fouls.front();
  EXPECT_LT(r.closestAfter, 1.0) << "did not go for the ball in PlayOn";
}

// Their free kick in midfield: our midfielder 2.9 m from the ball keeps the 2 m until the drop, then
// goes for the ball. Facing the ball with its spot behind it to the side, the walk turns and steps at
// once and used to curve to 2.2 m of the ball (the referee moved it away); `position` now keeps out of
// the ball's disc (walk_control.hpp keepOutOf, the detour round it).
TEST_F(SoccerTest, TheirFreeKickIsKeptClearOf) {
  startTrainedServer({"--sync", "--stop-after", "45", "--seed", "13", "--monitor-interval", "5"});
  startAgent("Roost", 6);  // midfielder, home (-6, 0)
  train(
      {"matNum6 matLeft"},
      "(agent (unum 6) (team Left) (move -4 2 0.4 -90))(ball (pos -4 -0.9 0.042))(playMode free_kick_right)");
  ASSERT_EQ(waitForServer(), 0);
  const RestartLog r = readRestart(readLog(), "free_kick_right", 6);
  ASSERT_TRUE(r.start) << "no free kick";
  ASSERT_TRUE(r.end) << "the ball was never dropped";
  EXPECT_GT(r.closestDuring, 2.0) << "came too near the ball during their free kick";
  EXPECT_FALSE(r.jumped) << "the referee had to move our player";
  EXPECT_TRUE(r.fouls.empty()) << r.fouls.front();
  EXPECT_LT(r.closestAfter, 1.0) << "did not go for the ball in PlayOn";
}

// Our free kick in midfield: our midfielder 1 m behind the ball plays it before the referee would drop it.
TEST_F(SoccerTest, OurFreeKickIsTaken) {
  startTrainedServer({"--sync", "--stop-after", "30", "--seed", "14", "--monitor-interval", "5"});
  startAgent("Roost", 6);
  train({"matNum6 matLeft"},
        "(agent (unum 6) (team Left) (move -5 0.3 0.4 0))(ball (pos -4 0 0.042))(playMode free_kick_left)");
  ASSERT_EQ(waitForServer(), 0);
  const RestartLog r = readRestart(readLog(), "free_kick_left", 6);
  ASSERT_TRUE(r.start) << "no free kick";
  ASSERT_TRUE(r.end) << "the free kick never ended";
  EXPECT_LT(*r.end - *r.start, 14.0) << "not taken: the referee dropped the ball";
  EXPECT_TRUE(r.fouls.empty()) << r.fouls.front();
}

}  // namespace
}  // namespace roost::test
