// Kidnapping with real processes: roost-server (sync mode, its default noise and restricted vision) and one
// roost-agent writing its belief log; once the agent is localized a trainer teleports it across the field
// without telling it. The world model must notice (the landmarks disagree with the estimate) and converge
// again. Everything is counted in simulated cycles from the game log and the belief log, never in wall time.
#include <gmock/gmock.h>

#include <cmath>
#include <fstream>
#include <map>
#include <optional>

#include "match_fixture.hpp"
#include "roost/net/connection.hpp"

namespace roost::test {
namespace {

using namespace std::chrono_literals;
using WorldKidnapTest = MatchFixture;

long centis(double t) {
  return std::lround(t * 100);
}

std::optional<double> sceneTime(const std::string& payload) {
  const auto at = payload.find("(time ");
  if (at == std::string::npos) return std::nullopt;
  return std::stod(payload.substr(at + 6, 32));
}

// Reads monitor frames until the simulated time reaches `t`; fails on a lost connection.
void waitForSimTime(net::Connection& monitor, double t) {
  for (;;) {
    const auto r = monitor.receiveFrame(60s);
    ASSERT_TRUE(r.ok()) << "monitor connection lost before t = " << t << ": " << r.reason;
    if (const auto now = sceneTime(r.payload); now && *now >= t) return;
  }
}

struct Truth {
  double x, y;
};

TEST_F(WorldKidnapTest, EstimateConvergesAgainAfterAnUnannouncedTeleport) {
  startServer({"--sync", "--stop-after", "60", "--seed", "3"});
  const auto beliefPath = dir_ / "belief.jsonl";
  startAgent("Roost", 1, {"--belief-log", beliefPath.string()});
  auto conn = net::Connection::connect("127.0.0.1", static_cast<std::uint16_t>(monitorPort_), 5s);
  ASSERT_TRUE(conn) << conn.error();

  // BeforeKickOff: the agent beams to its place and stands, looking around. Teleport it at 6 s across the
  // field, facing elsewhere; then let 8 simulated seconds pass.
  waitForSimTime(*conn, 6.0);
  ASSERT_TRUE(conn->sendFrame("(agent (unum 1) (team Left) (move 6 -5 0.4 120))").ok());
  waitForSimTime(*conn, 14.0);
  ASSERT_TRUE(conn->sendFrame("(killsim)").ok());
  ASSERT_EQ(waitForServer(), 0);

  std::map<long, Truth> truth;
  long moved = -1;
  for (const auto& cycle : readLog()) {
    if (cycle["agents"].empty()) continue;
    const long t = centis(cycle["t"].get<double>());
    const auto& pos = cycle["agents"][0]["pos"];
    truth[t] = {pos[0].get<double>(), pos[1].get<double>()};
    for (const auto& e : cycle.value("events", nlohmann::json::array())) {
      if (e.get<std::string>().rfind("trainer agent left 1 pos 6.00 -5.00", 0) == 0) moved = t;
    }
  }
  ASSERT_GE(moved, 0) << "the game log shows no teleport";

  // Errors of the filter, cycle by cycle, before and after the teleport.
  std::vector<double> before, after;
  std::ifstream in(beliefPath);
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    const long t = centis(j["t"].get<double>());
    const auto it = truth.find(t);
    if (it == truth.end() || j["pose"].is_null()) continue;
    const double error =
        std::hypot(j["pose"][0].get<double>() - it->second.x, j["pose"][1].get<double>() - it->second.y);
    if (t < moved && t >= moved - 100) before.push_back(error);  // the last second before
    if (t >= moved) after.push_back(error);
  }
  ASSERT_GE(before.size(), 40u);
  ASSERT_GE(after.size(), 350u);
  for (double e : before)
    EXPECT_LT(e, 0.3) << "not localized before the teleport";
  EXPECT_GT(after.front(), 5.0) << "the first estimate after the teleport should still be the old place";

  // Converged: within 0.25 m, and staying there for 100 cycles (2 s), starting within 250 cycles (5 s).
  std::size_t converged = after.size();
  for (std::size_t i = 0; i + 100 <= after.size(); ++i) {
    bool stays = true;
    for (std::size_t k = i; k < i + 100 && stays; ++k)
      stays = after[k] < 0.25;
    if (stays) {
      converged = i;
      break;
    }
  }
  ASSERT_LT(converged, after.size()) << "the estimate never settled within 0.25 m of the truth";
  EXPECT_LE(converged, 250u) << "converged only after " << converged << " cycles";
  std::printf("converged %zu cycles after the teleport\n", converged);
}

}  // namespace
}  // namespace roost::test
