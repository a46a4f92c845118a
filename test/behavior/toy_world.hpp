#pragma once
// Toy leaves and predicates for testing the engine without soccer: a 1-D robot that walks to a target,
// probes whose capability and status the test sets, and a tick counter. Header-only so that the
// benchmark and the fuzz target can use them too.

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "roost/behavior/generic_leaves.hpp"
#include "roost/behavior/registry.hpp"

namespace roost::behavior::toy {

struct World {
  double x = 0.0;                            // the 1-D robot's position, m
  std::map<std::string, double> capability;  // per probe label; 0.5 when absent
  std::map<std::string, double> confidence;  // per probe label; the probe's parameter when absent
  std::map<std::string, Status> status;      // per probe label; Running when absent
  std::map<std::string, bool> flags;
  std::map<std::string, int> entered;  // onEnter calls per label
  std::vector<std::string> ran;        // labels in tick order; the test clears it

  bool flag(const std::string& name) const {
    auto it = flags.find(name);
    return it != flags.end() && it->second;
  }
};

class Probe final : public Leaf {
 public:
  std::string label;
  double confidence = 1.0;

  void onEnter(Context& c) override { ++c.get<World>().entered[label]; }
  Capability capability(const Context& c, const Goal&) const override {
    const World& w = c.get<const World>();
    auto v = w.capability.find(label);
    auto k = w.confidence.find(label);
    return {v == w.capability.end() ? 0.5 : v->second, k == w.confidence.end() ? confidence : k->second};
  }
  Status tick(Context& c, const Goal&) override {
    World& w = c.get<World>();
    w.ran.push_back(label);
    auto s = w.status.find(label);
    return s == w.status.end() ? Status::Running : s->second;
  }
};

// Walks toward the goal's "x" argument (or its own target) at `speed`, 20 ms per tick.
class Walk final : public Leaf {
 public:
  double target = 0.0;
  double speed = 1.0;
  double tolerance = 0.05;

  double goalX(const Goal& g) const { return g.arg("x", target); }
  // Closer is more capable: 1 at the target, 0.5 one second of walking away.
  Capability capability(const Context& c, const Goal& g) const override {
    if (speed <= 0) return {0.0, 1.0};
    const double seconds = std::abs(goalX(g) - c.get<const World>().x) / speed;
    return {1.0 / (1.0 + seconds), 0.9};
  }
  Status tick(Context& c, const Goal& g) override {
    World& w = c.get<World>();
    w.ran.push_back("walk");
    const double to = goalX(g) - w.x;
    if (std::abs(to) <= tolerance) return Status::Success;
    const double stepLength = speed * 0.02;
    w.x += std::abs(to) < stepLength ? to : std::copysign(stepLength, to);
    return Status::Running;
  }
};

// Running for n ticks after it starts, then Success.
class Count final : public Leaf {
 public:
  int n = 3;
  std::string label = "count";
  void onEnter(Context&) override { done_ = 0; }
  Status tick(Context& c, const Goal&) override {
    c.get<World>().ran.push_back(label);
    return ++done_ >= n ? Status::Success : Status::Running;
  }

 private:
  int done_ = 0;
};

inline void registerToy(Registry& r) {
  r.leaf<Probe>("probe", "records its label; capability and status set by the test")
      .param("label", &Probe::label, Str().help("name recorded in World::ran"))
      .param("confidence", &Probe::confidence, Num().def(1.0).range(0.0, 1.0));
  r.leaf<Walk>("walk", "walks the 1-D robot to the goal's x or to target")
      .param("target", &Walk::target, Num().def(0.0).range(-50.0, 50.0).unit("m"))
      .param("speed", &Walk::speed, Num().def(1.0).range(0.0, 10.0).unit("m/s"))
      .param("tolerance", &Walk::tolerance, Num().def(0.05).range(0.001, 1.0).unit("m"));
  r.leaf<Count>("count", "running for n ticks, then success")
      .param("n", &Count::n, Int().def(3).range(1, 1000).unit("ticks"))
      .param("label", &Count::label, Str().def("count"));
  for (const char* name : {"a", "b", "c", "d"}) {
    const std::string key = name;
    r.predicate(
        "flag_" + key, [key](const Context& c) { return c.get<const World>().flag(key); }, "toy flag");
  }
  r.predicate(
      "at_target",
      [](const Context& c, const Goal& g) {
        return std::abs(c.get<const World>().x - g.arg("x", 0.0)) < 0.05;
      },
      "the robot is within 5 cm of the goal's x");
  r.predicate(
      "past_zero", [](const Context& c) { return c.get<const World>().x > 0.0; }, "x > 0");
  registerGenericLeaves(r);
}

}  // namespace roost::behavior::toy
