// roost-ball-drag-fit GAME.jsonl [--csv OUT.csv]: fits the ball filter's rolling drag k to roost-server's
// ball. Each trainer ball command with a velocity in the game log (docs/game-log.md, docs/monitor.md) starts
// a roll; the roll is followed while no other trainer command comes, the ball stays in the field and moves.
// For each roll, x(t) = x0 + v0 (1 - exp(-k t)) / k is fitted (k by golden-section search, x0 and v0 linear
// least squares for each k); then BallTracker, given the true positions of the first 0.3 s as sightings,
// predicts the rest of the roll with its default drag and with the fitted one, and the errors after 1, 2 and
// 3 s are printed. --csv writes the rolls (roll, t, x, y) for test/world/data/.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "roost/world/ball_tracker.hpp"

namespace {

using nlohmann::json;

struct Sample {
  double t;
  Eigen::Vector2d p;
};
using Roll = std::vector<Sample>;

constexpr double kMinSpeed = 0.05;  // m/s: slower than this the ball has stopped

bool startsRoll(const std::string& event) {
  // "trainer ball pos X Y Z vel VX VY VZ" with a non-zero horizontal velocity.
  std::istringstream in(event);
  std::string trainer, ball, pos, vel;
  double x, y, z, vx = 0, vy = 0;
  in >> trainer >> ball >> pos >> x >> y >> z >> vel >> vx >> vy;
  return trainer == "trainer" && ball == "ball" && vel == "vel" && std::hypot(vx, vy) > 0.1;
}

std::vector<Roll> readRolls(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<Roll> rolls;
  bool rolling = false;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("t") || !j.contains("ball") || !j["ball"].is_array() ||
        j["ball"].size() < 2 || !j["t"].is_number()) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": not a game log line");
    }
    bool trainer = false, start = false;
    for (const auto& e : j.value("events", json::array())) {
      const std::string text = e.is_string() ? e.get<std::string>() : "";
      trainer |= text.rfind("trainer", 0) == 0;
      start |= startsRoll(text);
    }
    const Sample s{j["t"].get<double>(), {j["ball"][0].get<double>(), j["ball"][1].get<double>()}};
    if (trainer) rolling = false;
    if (start) {
      rolls.emplace_back();
      rolling = true;
    }
    if (!rolling) continue;
    Roll& roll = rolls.back();
    const bool inField = std::abs(s.p.x()) < 15 && std::abs(s.p.y()) < 10;
    const bool moving = roll.size() < 5 ||
                        (s.p - roll[roll.size() - 5].p).norm() / (s.t - roll[roll.size() - 5].t) > kMinSpeed;
    if (!inField || !moving) {
      rolling = false;
      continue;
    }
    roll.push_back(s);
  }
  return rolls;
}

// Least squares x0, v0 for a given k; returns the summed squared residual.
double fitFor(const Roll& roll, double k, Eigen::Vector2d& x0, Eigen::Vector2d& v0) {
  Eigen::MatrixXd a(roll.size(), 2);
  Eigen::MatrixXd b(roll.size(), 2);
  for (std::size_t i = 0; i < roll.size(); ++i) {
    const double t = roll[i].t - roll.front().t;
    a(static_cast<Eigen::Index>(i), 0) = 1;
    a(static_cast<Eigen::Index>(i), 1) = (1 - std::exp(-k * t)) / k;
    b.row(static_cast<Eigen::Index>(i)) = roll[i].p.transpose();
  }
  const Eigen::MatrixXd sol = a.colPivHouseholderQr().solve(b);
  x0 = sol.row(0).transpose();
  v0 = sol.row(1).transpose();
  return (a * sol - b).squaredNorm();
}

double fitDrag(const Roll& roll) {
  double lo = 0.01, hi = 5;
  const double g = (std::sqrt(5.0) - 1) / 2;
  Eigen::Vector2d x0, v0;
  for (int i = 0; i < 80; ++i) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (fitFor(roll, a, x0, v0) < fitFor(roll, b, x0, v0)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  return (lo + hi) / 2;
}

// BallTracker sees the first 0.3 s, then predicts; the error at each later horizon (s), or NaN if the roll
// is shorter.
std::vector<double> predictionErrors(const Roll& roll, double drag, const std::vector<double>& horizons) {
  roost::world::BallTracker::Params params;
  params.drag = drag;
  roost::world::BallTracker ball(params);
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * 0.02 * 0.02;
  std::size_t i = 0;
  double last = roll.front().t;
  for (; i < roll.size() && roll[i].t - roll.front().t <= 0.3; ++i) {
    ball.predict(roll[i].t - last);
    last = roll[i].t;
    if (i == 0) {
      ball.reset(roll[i].p, r);
    } else {
      ball.update(roll[i].p, r);
    }
  }
  std::vector<double> errors(horizons.size(), std::nan(""));
  std::size_t h = 0;
  for (; i < roll.size() && h < horizons.size(); ++i) {
    ball.predict(roll[i].t - last);
    last = roll[i].t;
    while (h < horizons.size() && roll[i].t - roll.front().t >= 0.3 + horizons[h] - 1e-9) {
      errors[h++] = (ball.position() - roll[i].p).norm();
    }
  }
  return errors;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && !(argc == 4 && std::string(argv[2]) == "--csv")) {
    std::cerr << "usage: roost-ball-drag-fit GAME.jsonl [--csv OUT.csv]\n";
    return 2;
  }
  try {
    const auto rolls = readRolls(argv[1]);
    const double defaultDrag = roost::world::BallTracker::Params{}.drag;
    const std::vector<double> horizons{1, 2, 3};
    std::vector<double> drags;
    for (std::size_t r = 0; r < rolls.size(); ++r) {
      const Roll& roll = rolls[r];
      if (roll.size() < 50) continue;  // under a second: too short to fit
      const double k = fitDrag(roll);
      Eigen::Vector2d x0, v0;
      const double sse = fitFor(roll, k, x0, v0);
      drags.push_back(k);
      const auto withDefault = predictionErrors(roll, defaultDrag, horizons);
      const auto withFit = predictionErrors(roll, k, horizons);
      std::printf(
          "roll %zu: %.2f s, %.2f m, v0 %.2f m/s, k %.3f /s, rms %.4f m; prediction error after "
          "1/2/3 s: k %.3f: %.3f %.3f %.3f m, k fitted: %.3f %.3f %.3f m\n",
          r, roll.back().t - roll.front().t, (roll.back().p - roll.front().p).norm(), v0.norm(), k,
          std::sqrt(sse / static_cast<double>(roll.size())), defaultDrag, withDefault[0], withDefault[1],
          withDefault[2], withFit[0], withFit[1], withFit[2]);
    }
    if (drags.empty()) {
      std::cerr << "roost-ball-drag-fit: no roll of a second or more in " << argv[1] << "\n";
      return 1;
    }
    double mean = 0;
    for (double k : drags)
      mean += k / static_cast<double>(drags.size());
    std::printf("rolls %zu, mean fitted k %.3f /s (default %.3f)\n", drags.size(), mean, defaultDrag);
    if (argc == 4) {
      std::ofstream out(argv[3]);
      out << "roll,t,x,y\n";
      for (std::size_t r = 0; r < rolls.size(); ++r) {
        for (const auto& s : rolls[r])
          out << r << "," << s.t << "," << s.p.x() << "," << s.p.y() << "\n";
      }
      if (!out) throw std::runtime_error(std::string(argv[3]) + ": cannot write");
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "roost-ball-drag-fit: " << e.what() << "\n";
    return 1;
  }
}
