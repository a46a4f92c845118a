// roost-localization-report GAME.jsonl BELIEF.jsonl...: sets each agent's belief log (docs/agent-log.md)
// beside the ground truth of the roost-server game log (docs/game-log.md) and prints the localization and
// ball errors. Lines are joined on the time (2 decimals), the side and the uniform number.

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

std::map<Key, Truth> readGame(const std::string& path) {
  std::map<Key, Truth> truth;
  forEachLine(path, [&](const json& j, const std::string& where) {
    const long t = centis(number(j, "t", where));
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
  return truth;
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

int run(int argc, char** argv) {
  const auto truth = readGame(argv[1]);
  Stats pos, heading, naivePos, naiveHeading, ball;
  long lines = 0, joined = 0, noPose = 0, noNaive = 0, unmatched = 0, fallen = 0, ballNear = 0;
  for (int f = 2; f < argc; ++f) {
    forEachLine(argv[f], [&](const json& j, const std::string& where) {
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
      if (j.value("pose", json()).is_null()) {
        ++noPose;
      } else {
        const auto p = numbers(j["pose"], 3, where, "pose");
        pos.add(std::hypot(p[0] - tr.x, p[1] - tr.y));
        heading.add(std::abs(wrapDeg(p[2] - tr.headingDeg)));
      }
      if (j.value("naive", json()).is_null()) {
        ++noNaive;
      } else {
        const auto p = numbers(j["naive"], 3, where, "naive");
        naivePos.add(std::hypot(p[0] - tr.x, p[1] - tr.y));
        naiveHeading.add(std::abs(wrapDeg(p[2] - tr.headingDeg)));
      }
      if (std::hypot(tr.ballX - tr.x, tr.ballY - tr.y) <= 5.0) {
        ++ballNear;
        const json age = j.value("ball_seen_age", json());
        const json b = j.value("ball", json());
        if (age.is_number() && age.get<double>() <= 1.0 && !b.is_null()) {
          const auto p = numbers(b, 2, where, "ball");
          ball.add(std::hypot(p[0] - tr.ballX, p[1] - tr.ballY));
        }
      }
    });
  }
  std::printf("belief lines %ld, joined with the game log %ld, unmatched %ld, truly fallen %ld\n", lines,
              joined, unmatched, fallen);
  std::printf("cycles without a pose %ld, without a naive fix %ld, true ball within 5 m %ld\n", noPose,
              noNaive, ballNear);
  print("self position error", pos, "m", 0.10, true, 0.30);
  print("self heading error", heading, "deg", 3.0);
  print("naive position error", naivePos, "m", 0);
  print("naive heading error", naiveHeading, "deg", 0);
  print("ball error (within 5 m, seen <1 s)", ball, "m", 0.15);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: roost-localization-report GAME.jsonl BELIEF.jsonl...\n";
    return 2;
  }
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "roost-localization-report: " << e.what() << "\n";
    return 1;
  }
}
