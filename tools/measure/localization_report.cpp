// roost-localization-report GAME.jsonl BELIEF.jsonl... [-- GAME.jsonl BELIEF.jsonl...]...: sets each agent's
// belief log (docs/agent-log.md) beside the ground truth of the roost-server game log (docs/game-log.md) and
// prints the localization and ball errors, of the filter and of the naive localizer, over all cycles and
// split by whether the robot truly lies; several runs (each its game log and belief logs) give one report.
// Lines are joined on the time (2 decimals), the side and the uniform number. For every trainer move of an
// agent in the game log and every referee reposition (teleports the agent is not told of) it prints how many
// cycles both estimates take to come back within 0.25 m of the truth for good (a second).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / std::numbers::pi;

struct Truth {
  double x, y, headingDeg;
  double ballX, ballY;
  bool fallen;
};

using Key = std::tuple<long, std::string, int>;  // centiseconds, side, unum

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

long centis(double t) {
  return std::lround(t * 100);
}

double wrapDeg(double a) {
  return std::remainder(a, 360.0);
}

// The facing direction is the body's y axis rotated into the field frame by the torso quaternion [w,x,y,z].
double headingFromQuat(double w, double x, double y, double z) {
  const double fx = 2 * (x * y - w * z), fy = 1 - 2 * (x * x + z * z);
  return std::atan2(fy, fx) * kDeg;
}

double number(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_number()) throw Failure(where + ": '" + key + "' is not a number");
  return j[key].get<double>();
}

// [x, y, ...] with at least n numbers.
std::vector<double> numbers(const json& v, std::size_t n, const std::string& where, const char* key) {
  if (!v.is_array() || v.size() < n)
    throw Failure(where + ": '" + key + "' is not an array of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].is_number()) throw Failure(where + ": '" + key + "' holds a non-number");
    out.push_back(v[i].get<double>());
  }
  return out;
}

template <class Fn>
void forEachLine(const std::string& path, Fn fn) {
  std::ifstream in(path);
  if (!in) throw Failure(path + ": cannot open");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(n);
    json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) throw Failure(where + ": not a JSON object");
    fn(j, where);
  }
}

using Agent = std::pair<std::string, int>;  // side, unum
using RunAgent = std::pair<int, Agent>;     // run (index of the game log), agent

struct Game {
  std::map<Key, Truth> truth;
  std::map<Agent, std::vector<long>> teleports;  // centiseconds of each trainer move of that agent
};

Game readGame(const std::string& path) {
  Game game;
  auto& truth = game.truth;
  forEachLine(path, [&](const json& j, const std::string& where) {
    const long t = centis(number(j, "t", where));
    for (const auto& e : j.value("events", json::array())) {
      // "trainer agent left 1 pos 2.00 3.00 0.40 rot 90.0"
      char side[16] = {};
      int unum = 0;
      if (!e.is_string()) continue;
      const std::string text = e.get<std::string>();
      // ... and the referee's "foul left 2 incapable (repositioned)": a teleport as well.
      const bool moved = std::sscanf(text.c_str(), "trainer agent %15s %d", side, &unum) == 2 ||
                         (std::sscanf(text.c_str(), "foul %15s %d", side, &unum) == 2 &&
                          text.find("(repositioned)") != std::string::npos);
      if (moved) game.teleports[{side, unum}].push_back(t);
    }
    const auto ball = numbers(j.value("ball", json()), 2, where, "ball");
    if (!j.contains("agents") || !j["agents"].is_array()) throw Failure(where + ": no 'agents' array");
    for (const auto& a : j["agents"]) {
      const auto pos = numbers(a.value("pos", json()), 2, where, "pos");
      const auto q = numbers(a.value("quat", json()), 4, where, "quat");
      const std::string side = a.value("team", "");
      const int unum = a.value("unum", 0);
      truth[{t, side, unum}] = {pos[0],  pos[1],  headingFromQuat(q[0], q[1], q[2], q[3]),
                                ball[0], ball[1], a.value("fallen", false)};
    }
  });
  return game;
}

struct Stats {
  std::vector<double> values;
  void add(double v) { values.push_back(v); }
  // Nearest-rank percentile.
  double percentile(double p) {
    std::sort(values.begin(), values.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    return values[std::max<std::size_t>(rank, 1) - 1];
  }
};

void print(const char* what, Stats& s, const char* unit, double target, bool with95 = true,
           double target95 = 0) {
  if (s.values.empty()) {
    std::printf("%-34s no samples\n", what);
    return;
  }
  const double median = s.percentile(0.5), p95 = s.percentile(0.95);
  std::printf("%-34s median %.3f %s", what, median, unit);
  if (target > 0) std::printf(" (target <= %.2f: %s)", target, median <= target ? "met" : "MISSED");
  if (with95) {
    std::printf(", 95th %.3f %s", p95, unit);
    if (target95 > 0) std::printf(" (target <= %.2f: %s)", target95, p95 <= target95 ? "met" : "MISSED");
  }
  std::printf(", n %zu\n", s.values.size());
}

struct Sample {
  long t;
  double filter, naive;  // position errors, m (NaN: no estimate)
};

// Cycles after a teleport until the error falls below `threshold` and stays there for `hold` samples (or up
// to the next teleport, if that comes first); -1 if that does not happen within `window` cycles.
long recoveryCycles(const std::vector<Sample>& samples, long from, long until, double Sample::*error,
                    double threshold, int hold, long window) {
  const long end = std::min(until, from + 2 * window);
  long candidate = -1;
  int good = 0;
  for (const auto& s : samples) {
    if (s.t <= from) continue;
    if (s.t >= end) break;
    if (s.*error < threshold) {  // false for NaN (no estimate)
      if (candidate < 0) candidate = s.t;
      if (++good >= hold) break;
    } else {
      candidate = -1;
      good = 0;
    }
  }
  if (candidate < 0 || candidate - from > 2 * window) return -1;
  return (candidate - from) / 2;  // centiseconds to 20 ms cycles
}

void printRecovery(const char* what, std::vector<long> cycles) {
  long failed = 0;
  Stats s;
  for (long c : cycles) {
    if (c < 0) {
      ++failed;
    } else {
      s.add(static_cast<double>(c));
    }
  }
  std::printf("%-34s", what);
  if (!s.values.empty()) {
    std::printf(" median %.0f cycles, 95th %.0f, max %.0f", s.percentile(0.5), s.percentile(0.95),
                s.percentile(1.0));
  }
  std::printf(" (%zu recovered, %ld not within 5 s)\n", s.values.size(), failed);
}

int run(const std::vector<std::vector<std::string>>& runs) {
  std::map<RunAgent, std::vector<Sample>> series;
  std::map<RunAgent, std::vector<long>> teleports;
  Stats pos, heading, naivePos, naiveHeading, ball, ballSettled;
  Stats posUpright, posFallen, naiveUpright, naiveFallen;
  long lines = 0, joined = 0, noPose = 0, noNaive = 0, unmatched = 0, fallen = 0, ballNear = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Game game = readGame(runs[r][0]);
    const auto& truth = game.truth;
    for (const auto& [agent, moves] : game.teleports)
      teleports[{static_cast<int>(r), agent}] = moves;
    for (std::size_t f = 1; f < runs[r].size(); ++f) {
      forEachLine(runs[r][f], [&](const json& j, const std::string& where) {
        ++lines;
        const Key key{centis(number(j, "t", where)), j.value("side", ""),
                      static_cast<int>(number(j, "unum", where))};
        const auto it = truth.find(key);
        if (it == truth.end()) {
          ++unmatched;
          return;
        }
        ++joined;
        const Truth& tr = it->second;
        if (tr.fallen) ++fallen;
        Sample sample{std::get<0>(key), std::nan(""), std::nan("")};
        if (j.value("pose", json()).is_null()) {
          ++noPose;
        } else {
          const auto p = numbers(j["pose"], 3, where, "pose");
          sample.filter = std::hypot(p[0] - tr.x, p[1] - tr.y);
          pos.add(sample.filter);
          (tr.fallen ? posFallen : posUpright).add(sample.filter);
          heading.add(std::abs(wrapDeg(p[2] - tr.headingDeg)));
        }
        if (j.value("naive", json()).is_null()) {
          ++noNaive;
        } else {
          const auto p = numbers(j["naive"], 3, where, "naive");
          sample.naive = std::hypot(p[0] - tr.x, p[1] - tr.y);
          naivePos.add(sample.naive);
          (tr.fallen ? naiveFallen : naiveUpright).add(sample.naive);
          naiveHeading.add(std::abs(wrapDeg(p[2] - tr.headingDeg)));
        }
        series[{static_cast<int>(r), {std::get<1>(key), std::get<2>(key)}}].push_back(sample);
        if (std::hypot(tr.ballX - tr.x, tr.ballY - tr.y) <= 5.0) {
          ++ballNear;
          const json age = j.value("ball_seen_age", json());
          const json b = j.value("ball", json());
          if (age.is_number() && age.get<double>() <= 1.0 && !b.is_null()) {
            const auto p = numbers(b, 2, where, "ball");
            const double error = std::hypot(p[0] - tr.ballX, p[1] - tr.ballY);
            ball.add(error);
            // A trainer move puts the agent and the ball elsewhere: until the pose has recovered the ball
            // is seen from the wrong place.
            const auto moves = game.teleports.find({std::get<1>(key), std::get<2>(key)});
            const bool afterMove = moves != game.teleports.end() &&
                                   std::any_of(moves->second.begin(), moves->second.end(), [&](long m) {
                                     return std::get<0>(key) >= m - 2 && std::get<0>(key) < m + 200;
                                   });
            if (!afterMove) ballSettled.add(error);
          }
        }
      });
    }
  }
  std::printf("runs %zu, ", runs.size());
  std::printf("belief lines %ld, joined with the game log %ld, unmatched %ld, truly fallen %ld\n", lines,
              joined, unmatched, fallen);
  std::printf("cycles without a pose %ld, without a naive fix %ld, true ball within 5 m %ld\n", noPose,
              noNaive, ballNear);
  print("self position error", pos, "m", 0.10, true, 0.30);
  print("self heading error", heading, "deg", 3.0);
  print("naive position error", naivePos, "m", 0);
  print("naive heading error", naiveHeading, "deg", 0);
  print("ball error (within 5 m, seen <1 s)", ball, "m", 0.15);
  if (!teleports.empty()) print("  ball, not within 2 s of a teleport", ballSettled, "m", 0.15);
  print("  upright: self position error", posUpright, "m", 0);
  print("  upright: naive position error", naiveUpright, "m", 0);
  print("  fallen: self position error", posFallen, "m", 0);
  print("  fallen: naive position error", naiveFallen, "m", 0);

  // Kidnapping: every trainer move of an agent, until the error is below 0.25 m for a second.
  constexpr double kThreshold = 0.25;
  constexpr int kHold = 50;
  constexpr long kWindow = 250;
  std::vector<long> filterRecovery, naiveRecovery;
  for (auto& [agent, samples] : series) {
    std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.t < b.t; });
    const auto moves = teleports.find(agent);
    if (moves == teleports.end()) continue;
    for (std::size_t m = 0; m < moves->second.size(); ++m) {
      const long from = moves->second[m] - 2;  // the event is on the first line that shows the new place
      const long until = m + 1 < moves->second.size() ? moves->second[m + 1] - 2 : from + 2 * kWindow + 2;
      filterRecovery.push_back(
          recoveryCycles(samples, from, until, &Sample::filter, kThreshold, kHold, kWindow));
      naiveRecovery.push_back(
          recoveryCycles(samples, from, until, &Sample::naive, kThreshold, kHold, kWindow));
    }
  }
  if (!filterRecovery.empty()) {
    std::printf(
        "teleports %zu (trainer moves, referee repositions): cycles until the error stays < %.2f m for %d "
        "cycles\n",
        filterRecovery.size(), kThreshold, kHold);
    printRecovery("  filter recovery", filterRecovery);
    printRecovery("  naive recovery", naiveRecovery);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Runs separated by "--": GAME.jsonl BELIEF.jsonl... [-- GAME.jsonl BELIEF.jsonl...]...
  std::vector<std::vector<std::string>> runs(1);
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--") {
      runs.emplace_back();
    } else {
      runs.back().push_back(argv[i]);
    }
  }
  for (const auto& r : runs) {
    if (r.size() < 2) {
      std::cerr << "usage: roost-localization-report GAME.jsonl BELIEF.jsonl... [-- GAME.jsonl "
                   "BELIEF.jsonl...]...\n";
      return 2;
    }
  }
  try {
    return run(runs);
  } catch (const std::exception& e) {
    std::cerr << "roost-localization-report: " << e.what() << "\n";
    return 1;
  }
}
