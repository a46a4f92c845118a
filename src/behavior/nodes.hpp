#pragma once
// The node kinds of a loaded tree and their tick rules (docs/behavior.md describes the rules).

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "roost/behavior/expression.hpp"
#include "roost/behavior/leaf.hpp"
#include "roost/behavior/registry.hpp"
#include "roost/behavior/trace.hpp"

namespace roost::behavior::detail {

enum class Kind : std::uint8_t { Leaf, Behavior, Sequence, Loop, Priority };
const char* kindName(Kind kind);

inline constexpr std::size_t kNoTrace = std::numeric_limits<std::size_t>::max();

struct TickState {
  Context& context;
  double now;
  std::uint64_t tick;
  Trace* trace;
  int depth = 0;

  std::size_t push(TraceEntry entry);
  // Adds a note to a trace entry; `text()` is only called (and allocates) when tracing.
  template <class F>
  void note(std::size_t index, F&& text) {
    if (trace != nullptr && index != kNoTrace) addNote(index, text());
  }
  void addNote(std::size_t index, std::string text);
};

class Node;

// A parent-to-child link: an inline child or a <use ref="..."> with its own optional precondition.
struct Edge {
  Node* node = nullptr;
  std::string ref;  // the referenced name; empty for an inline child
  Expression when;
  int line = 0;

  // The edge's precondition and the child's own `when`.
  bool gate(const TickState& state, const Goal& goal) const;
};

class Node {
 public:
  explicit Node(Kind k) : kind(k) {}
  virtual ~Node() = default;

  Kind kind;
  std::string name;
  bool anonymous = false;
  int line = 0;
  Expression when;  // precondition: capability is 0 while false; gates sequence and priority entries
  Expression goal;  // own goal: when true the behavior succeeds without running
  bool commit = false;
  bool sicc = false;

  // Run-time state as of the last tick that ran this node.
  std::uint64_t lastTick = 0;  // 0: never ran (tick numbers start at 1)
  Status lastStatus = Status::Success;
  bool committed = false;

  bool runningInto(std::uint64_t tick) const { return lastTick + 1 == tick && lastStatus == Status::Running; }
  bool committedAt(std::uint64_t tick) const { return committed && lastTick + 1 >= tick; }

  // Ticks this node once per tick (a node shared by two active parents runs once, the second gets the
  // status).
  Status run(TickState& state, const Goal& goal);
  // Capability for `goal` this tick (memoised per tick and goal); 0 while `when` is false.
  Capability capability(TickState& state, const Goal& goal);

  virtual std::string what() const { return kindName(kind); }
  virtual void forEachEdge(const std::function<void(Edge&)>& visit) = 0;
  void forEachChild(const std::function<void(const Node&)>& visit) const;
  // Kind, attributes and parameters on one line (no children).
  virtual std::string header() const;
  // The indented definition below this node's header line.
  virtual void describeBody(std::string& out, int depth, std::set<const Node*>& seen) const = 0;
  void describe(std::string& out, int depth, std::set<const Node*>& seen, const Edge* via) const;
  std::string signature() const;

  virtual void carryFrom(const Node& old);

 protected:
  virtual Capability computeCapability(TickState& state, const Goal& goal) = 0;
  virtual void enter(TickState&) {}
  virtual Status step(TickState& state, const Goal& goal, std::size_t traceIndex) = 0;
  virtual bool childCommitted(std::uint64_t tick) const = 0;

 private:
  std::uint64_t capabilityTick_ = 0;
  const Goal* capabilityGoal_ = nullptr;
  Capability capability_;
};

class LeafNode final : public Node {
 public:
  LeafNode() : Node(Kind::Leaf) {}
  const LeafTypeInfo* type = nullptr;
  std::unique_ptr<Leaf> leaf;
  std::vector<std::pair<const ParamDef*, ParamValue>> values;  // every declared parameter, set or default
  bool needsEnter = false;

  std::string what() const override { return "leaf " + type->name; }
  void forEachEdge(const std::function<void(Edge&)>&) override {}
  std::string header() const override;
  void describeBody(std::string&, int, std::set<const Node*>&) const override {}
  void carryFrom(const Node& old) override;

 protected:
  Capability computeCapability(TickState& state, const Goal& goal) override;
  void enter(TickState& state) override;
  Status step(TickState& state, const Goal& goal, std::size_t traceIndex) override;
  bool childCommitted(std::uint64_t) const override { return false; }
};

// BATS composite: steps in sequence, slots of a step in parallel, candidates of a slot compete.
class BehaviorNode final : public Node {
 public:
  struct Slot {
    Expression goalExpr;
    std::vector<GoalArg> args;
    Goal goal;  // views goalExpr's text and args; set by finish()
    double hysteresis = 0.0;
    std::vector<Edge> candidates;
    std::vector<Capability> scratch;
    int line = 0;
    int current = -1;
    bool done = false;
  };
  struct StepDef {
    std::vector<Slot> slots;
    int line = 0;
  };

  BehaviorNode() : Node(Kind::Behavior) {}
  std::vector<StepDef> steps;
  std::size_t stepIndex = 0;

  // Call once the steps are complete and will not move again.
  void finish();
  void forEachEdge(const std::function<void(Edge&)>& visit) override;
  void describeBody(std::string& out, int depth, std::set<const Node*>& seen) const override;
  void carryFrom(const Node& old) override;

 protected:
  Capability computeCapability(TickState& state, const Goal& goal) override;
  void enter(TickState& state) override;
  Status step(TickState& state, const Goal& goal, std::size_t traceIndex) override;
  bool childCommitted(std::uint64_t tick) const override;

 private:
  void resetSlots(StepDef& step);
  // Runs the current step once; true when all its slots are done.
  bool runStep(TickState& state, bool& failed, std::size_t traceIndex);
  int choose(TickState& state, Slot& slot, std::size_t slotTrace);
};

class SequenceNode final : public Node {
 public:
  enum class OnFalse : std::uint8_t { Wait, Skip, Fail };
  SequenceNode() : Node(Kind::Sequence) {}
  std::vector<Edge> children;
  OnFalse onFalse = OnFalse::Wait;
  std::size_t index = 0;
  bool started = false;

  std::string header() const override;
  void forEachEdge(const std::function<void(Edge&)>& visit) override;
  void describeBody(std::string& out, int depth, std::set<const Node*>& seen) const override;
  void carryFrom(const Node& old) override;

 protected:
  Capability computeCapability(TickState& state, const Goal& goal) override;
  void enter(TickState& state) override;
  Status step(TickState& state, const Goal& goal, std::size_t traceIndex) override;
  bool childCommitted(std::uint64_t tick) const override;
};

class LoopNode final : public Node {
 public:
  LoopNode() : Node(Kind::Loop) {}
  Edge child;
  Expression whileExpr;
  double duration = 0.0;   // seconds; 0: no time limit
  std::int64_t count = 0;  // iterations; 0: no limit
  double startTime = 0.0;
  std::int64_t iterations = 0;

  std::string header() const override;
  void forEachEdge(const std::function<void(Edge&)>& visit) override { visit(child); }
  void describeBody(std::string& out, int depth, std::set<const Node*>& seen) const override;
  void carryFrom(const Node& old) override;

 protected:
  Capability computeCapability(TickState& state, const Goal& goal) override;
  void enter(TickState& state) override;
  Status step(TickState& state, const Goal& goal, std::size_t traceIndex) override;
  bool childCommitted(std::uint64_t tick) const override;
};

class PriorityNode final : public Node {
 public:
  PriorityNode() : Node(Kind::Priority) {}
  std::vector<Edge> children;  // highest priority first
  bool preemptCommitted = false;
  int current = -1;

  std::string header() const override;
  void forEachEdge(const std::function<void(Edge&)>& visit) override;
  void describeBody(std::string& out, int depth, std::set<const Node*>& seen) const override;
  void carryFrom(const Node& old) override;

 protected:
  Capability computeCapability(TickState& state, const Goal& goal) override;
  void enter(TickState& state) override;
  Status step(TickState& state, const Goal& goal, std::size_t traceIndex) override;
  bool childCommitted(std::uint64_t tick) const override;
};

struct TreeData {
  std::string source;
  std::string rootName;
  Node* root = nullptr;
  std::vector<std::unique_ptr<Node>> nodes;
  std::map<std::string, Node*, std::less<>> byName;
  std::uint64_t ticks = 0;
  Goal rootGoal;
};

}  // namespace roost::behavior::detail
