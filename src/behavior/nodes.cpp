#include "nodes.hpp"

#include <algorithm>
#include <cstdio>

namespace roost::behavior::detail {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

std::string named(const Node& node, const Capability& c) {
  return node.name + " (" + number(c.value) + ")";
}

void indent(std::string& out, int depth) {
  out.append(static_cast<std::size_t>(depth) * 2, ' ');
}

void describeEdges(const std::vector<Edge>& edges, std::string& out, int depth, std::set<const Node*>& seen) {
  for (const Edge& edge : edges)
    edge.node->describe(out, depth, seen, &edge);
}

}  // namespace

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::Leaf:
      return "leaf";
    case Kind::Behavior:
      return "behavior";
    case Kind::Sequence:
      return "sequence";
    case Kind::Loop:
      return "loop";
    case Kind::Priority:
      return "priority";
  }
  return "?";
}

std::size_t TickState::push(TraceEntry entry) {
  entry.depth = depth;
  trace->entries.push_back(std::move(entry));
  return trace->entries.size() - 1;
}

void TickState::addNote(std::size_t index, std::string text) {
  std::string& note = trace->entries[index].note;
  if (!note.empty()) note += "; ";
  note += text;
}

bool Edge::gate(const TickState& state, const Goal& goal) const {
  return when.eval(state.context, goal) && node->when.eval(state.context, goal);
}

// ---- Node ----

Status Node::run(TickState& state, const Goal& g) {
  if (lastTick == state.tick) {
    if (state.trace != nullptr) {
      TraceEntry entry{TraceEntry::Kind::Node, 0, name, what(), lastStatus, false, {}, committed,
                       "already ran this tick"};
      state.push(std::move(entry));
    }
    return lastStatus;
  }
  const bool fresh = !runningInto(state.tick);
  std::size_t traceIndex = kNoTrace;
  if (state.trace != nullptr) {
    TraceEntry entry;
    entry.name = name;
    entry.what = what();
    traceIndex = state.push(std::move(entry));
  }
  if (fresh) {
    committed = false;
    enter(state);
  }
  Status status;
  ++state.depth;
  if (!goal.empty() && goal.eval(state.context, g)) {
    status = Status::Success;
    state.note(traceIndex, [&] { return std::string("goal achieved"); });
  } else {
    status = step(state, g, traceIndex);
  }
  --state.depth;
  lastTick = state.tick;
  lastStatus = status;
  committed = status == Status::Running && (commit || (sicc && childCommitted(state.tick)));
  if (traceIndex != kNoTrace) {
    TraceEntry& entry = state.trace->entries[traceIndex];
    entry.status = status;
    entry.committed = committed;
    if (capabilityTick_ == state.tick) {
      entry.hasCapability = true;
      entry.capability = capability_;
    }
  }
  return status;
}

Capability Node::capability(TickState& state, const Goal& g) {
  if (capabilityTick_ == state.tick && capabilityGoal_ == &g) return capability_;
  Capability c{0.0, 1.0};
  if (when.eval(state.context, g)) c = clamped(computeCapability(state, g));
  capabilityTick_ = state.tick;
  capabilityGoal_ = &g;
  capability_ = c;
  return c;
}

void Node::forEachChild(const std::function<void(const Node&)>& visit) const {
  const_cast<Node*>(this)->forEachEdge([&](Edge& edge) { visit(*edge.node); });
}

std::string Node::header() const {
  std::string out = what();
  if (commit) out += " commit";
  if (sicc) out += " sicc";
  if (!when.empty()) out += " when=\"" + when.text() + "\"";
  if (!goal.empty()) out += " goal=\"" + goal.text() + "\"";
  return out;
}

void Node::describe(std::string& out, int depth, std::set<const Node*>& seen, const Edge* via) const {
  indent(out, depth);
  out += name;
  if (via != nullptr && !via->when.empty()) out += " [use when=\"" + via->when.text() + "\"]";
  if (!seen.insert(this).second) {
    out += " (shared, defined above)\n";
    return;
  }
  out += ": " + header() + "\n";
  describeBody(out, depth + 1, seen);
}

std::string Node::signature() const {
  std::string out = header();
  const_cast<Node*>(this)->forEachEdge([&](Edge& edge) {
    out += " -> " + edge.node->name;
    if (!edge.when.empty()) out += "[" + edge.when.text() + "]";
  });
  return out;
}

void Node::carryFrom(const Node& old) {
  lastTick = old.lastTick;
  lastStatus = old.lastStatus;
  committed = old.committed;
}

// ---- LeafNode ----

std::string LeafNode::header() const {
  std::string out = Node::header();
  for (const auto& [def, value] : values) {
    out += " " + def->name + "=" + formatValue(value);
    if (!def->unit.empty()) out += " " + def->unit;
  }
  return out;
}

void LeafNode::carryFrom(const Node& old) {
  Node::carryFrom(old);
  needsEnter = true;
}

Capability LeafNode::computeCapability(TickState& state, const Goal& g) {
  return leaf->capability(state.context, g);
}

void LeafNode::enter(TickState& state) {
  needsEnter = false;
  leaf->onEnter(state.context);
}

Status LeafNode::step(TickState& state, const Goal& g, std::size_t) {
  if (needsEnter) enter(state);
  return leaf->tick(state.context, g);
}

// ---- BehaviorNode ----

void BehaviorNode::finish() {
  for (StepDef& s : steps) {
    for (Slot& slot : s.slots) {
      slot.goal = Goal{slot.goalExpr.text(), slot.args};
      slot.scratch.resize(slot.candidates.size());
    }
  }
}

void BehaviorNode::forEachEdge(const std::function<void(Edge&)>& visit) {
  for (StepDef& s : steps) {
    for (Slot& slot : s.slots) {
      for (Edge& edge : slot.candidates)
        visit(edge);
    }
  }
}

void BehaviorNode::describeBody(std::string& out, int depth, std::set<const Node*>& seen) const {
  for (std::size_t i = 0; i < steps.size(); ++i) {
    indent(out, depth);
    out += "step " + std::to_string(i + 1) + "\n";
    for (const Slot& slot : steps[i].slots) {
      indent(out, depth + 1);
      out += "slot";
      if (!slot.goalExpr.empty()) out += " goal=\"" + slot.goalExpr.text() + "\"";
      for (const GoalArg& arg : slot.args)
        out += " " + arg.name + "=" + formatValue(arg.value);
      if (slot.hysteresis > 0) out += " hysteresis=" + formatValue(slot.hysteresis);
      out += "\n";
      describeEdges(slot.candidates, out, depth + 2, seen);
    }
  }
}

void BehaviorNode::carryFrom(const Node& old) {
  Node::carryFrom(old);
  const auto& previous = static_cast<const BehaviorNode&>(old);
  stepIndex = 0;
  for (StepDef& s : steps)
    resetSlots(s);
  if (previous.stepIndex >= steps.size()) return;
  stepIndex = previous.stepIndex;
  StepDef& mine = steps[stepIndex];
  const StepDef& theirs = previous.steps[previous.stepIndex];
  for (std::size_t i = 0; i < mine.slots.size() && i < theirs.slots.size(); ++i) {
    Slot& slot = mine.slots[i];
    const Slot& before = theirs.slots[i];
    slot.done = before.done;
    if (before.current < 0) continue;
    const std::string& chosen = before.candidates[static_cast<std::size_t>(before.current)].node->name;
    for (std::size_t c = 0; c < slot.candidates.size(); ++c) {
      if (slot.candidates[c].node->name == chosen) slot.current = static_cast<int>(c);
    }
  }
}

Capability BehaviorNode::computeCapability(TickState& state, const Goal&) {
  if (steps.empty()) return {0.0, 1.0};
  const bool running = runningInto(state.tick) || lastTick == state.tick;
  StepDef& s = steps[running ? stepIndex : 0];
  Capability result{1.0, 1.0};
  for (Slot& slot : s.slots) {
    if (running && slot.done) continue;
    if (!slot.goalExpr.empty() && slot.goalExpr.eval(state.context, slot.goal)) continue;
    Capability best{0.0, 1.0};
    for (Edge& edge : slot.candidates) {
      if (!edge.when.eval(state.context, slot.goal)) continue;
      const Capability c = edge.node->capability(state, slot.goal);
      if (c.value > best.value || (c.value == best.value && c.confidence > best.confidence)) best = c;
    }
    result.value = std::min(result.value, best.value);
    result.confidence = std::min(result.confidence, best.confidence);
  }
  return result;
}

void BehaviorNode::resetSlots(StepDef& s) {
  for (Slot& slot : s.slots) {
    slot.current = -1;
    slot.done = false;
  }
}

void BehaviorNode::enter(TickState&) {
  stepIndex = 0;
  for (StepDef& s : steps)
    resetSlots(s);
}

int BehaviorNode::choose(TickState& state, Slot& slot, std::size_t slotTrace) {
  const std::size_t n = slot.candidates.size();
  int best = -1;
  for (std::size_t i = 0; i < n; ++i) {
    const Edge& edge = slot.candidates[i];
    Capability c{0.0, 1.0};
    if (edge.when.eval(state.context, slot.goal)) c = edge.node->capability(state, slot.goal);
    slot.scratch[i] = c;
    if (c.value <= 0.0) continue;
    if (best < 0) {
      best = static_cast<int>(i);
      continue;
    }
    const Capability& b = slot.scratch[static_cast<std::size_t>(best)];
    if (c.value > b.value || (c.value == b.value && c.confidence > b.confidence)) best = static_cast<int>(i);
  }
  const int current = slot.current;
  const bool tracing = state.trace != nullptr;
  auto nameOf = [&](int i) {
    return named(*slot.candidates[static_cast<std::size_t>(i)].node,
                 slot.scratch[static_cast<std::size_t>(i)]);
  };
  if (current >= 0) {
    Node& node = *slot.candidates[static_cast<std::size_t>(current)].node;
    const Capability& c = slot.scratch[static_cast<std::size_t>(current)];
    if (c.value > 0.0 && node.committedAt(state.tick)) {
      if (tracing && best != current)
        state.note(slotTrace, [&] {
          return std::string("kept committed " + nameOf(current) + " over " + nameOf(best));
        });
      return current;
    }
    if (c.value > 0.0 && best >= 0 &&
        c.value + slot.hysteresis >= slot.scratch[static_cast<std::size_t>(best)].value) {
      if (tracing && best != current)
        state.note(slotTrace,
                   [&] { return std::string("kept " + nameOf(current) + " on a tie with " + nameOf(best)); });
      return current;
    }
    if (tracing) {
      std::string why = node.committedAt(state.tick) ? "committed " + node.name + " no longer achievable (0)"
                        : c.value <= 0.0             ? node.name + " no longer capable (0)"
                                                     : "switched from " + nameOf(current);
      state.note(slotTrace, [&] {
        return std::string(best >= 0 ? why + " to " + nameOf(best) : why + "; no capable candidate");
      });
    }
    return best;
  }
  if (tracing)
    state.note(slotTrace,
               [&] { return std::string(best >= 0 ? "chose " + nameOf(best) : "no capable candidate"); });
  return best;
}

bool BehaviorNode::runStep(TickState& state, bool& failed, std::size_t traceIndex) {
  StepDef& s = steps[stepIndex];
  if (steps.size() > 1)
    state.note(traceIndex, [&] {
      return std::string("step " + std::to_string(stepIndex + 1) + "/" + std::to_string(steps.size()));
    });
  bool allDone = true;
  for (Slot& slot : s.slots) {
    if (slot.done) continue;
    std::size_t slotTrace = kNoTrace;
    if (state.trace != nullptr) {
      TraceEntry entry;
      entry.kind = TraceEntry::Kind::Slot;
      entry.name = slot.goalExpr.empty() ? "slot" : "slot(" + slot.goalExpr.text() + ")";
      entry.what = "slot";
      slotTrace = state.push(std::move(entry));
    }
    if (!slot.goalExpr.empty() && slot.goalExpr.eval(state.context, slot.goal)) {
      if (slotTrace != kNoTrace) state.trace->entries[slotTrace].status = Status::Success;
      continue;
    }
    const int chosen = choose(state, slot, slotTrace);
    slot.current = chosen;
    if (chosen < 0) {
      failed = true;
      if (slotTrace != kNoTrace) state.trace->entries[slotTrace].status = Status::Failure;
      return false;
    }
    ++state.depth;
    Status status = Status::Running;
    for (std::size_t i = 0; i < slot.candidates.size(); ++i) {
      Edge& edge = slot.candidates[i];
      if (static_cast<int>(i) == chosen) {
        status = edge.node->run(state, slot.goal);
      } else if (state.trace != nullptr) {
        TraceEntry entry;
        entry.kind = TraceEntry::Kind::Candidate;
        entry.name = edge.node->name;
        entry.what = edge.node->what();
        entry.hasCapability = true;
        entry.capability = slot.scratch[i];
        entry.committed = edge.node->committedAt(state.tick);
        state.push(std::move(entry));
      }
    }
    --state.depth;
    if (slotTrace != kNoTrace) state.trace->entries[slotTrace].status = status;
    if (status == Status::Success && slot.goalExpr.empty()) {
      slot.done = true;
    } else {
      allDone = false;
      if (status == Status::Failure) {
        state.note(slotTrace, [&] {
          return std::string(slot.candidates[static_cast<std::size_t>(chosen)].node->name + " failed");
        });
        slot.current = -1;
      }
    }
  }
  return allDone;
}

Status BehaviorNode::step(TickState& state, const Goal&, std::size_t traceIndex) {
  if (steps.empty()) return Status::Failure;
  for (;;) {
    bool failed = false;
    if (!runStep(state, failed, traceIndex)) return failed ? Status::Failure : Status::Running;
    ++stepIndex;
    if (stepIndex >= steps.size()) {
      stepIndex = 0;
      resetSlots(steps[0]);
      state.note(traceIndex, [&] { return std::string("last step achieved"); });
      return Status::Success;
    }
    resetSlots(steps[stepIndex]);
    state.note(traceIndex,
               [&] { return std::string("step " + std::to_string(stepIndex) + " achieved, advancing"); });
  }
}

bool BehaviorNode::childCommitted(std::uint64_t tick) const {
  const StepDef& s = steps[stepIndex];
  for (const Slot& slot : s.slots) {
    if (slot.current < 0) continue;
    const Node& node = *slot.candidates[static_cast<std::size_t>(slot.current)].node;
    if (node.committed && node.lastTick == tick) return true;
  }
  return false;
}

// ---- SequenceNode ----

std::string SequenceNode::header() const {
  std::string out = Node::header();
  if (onFalse == OnFalse::Skip) out += " on-false=skip";
  if (onFalse == OnFalse::Fail) out += " on-false=fail";
  return out;
}

void SequenceNode::forEachEdge(const std::function<void(Edge&)>& visit) {
  for (Edge& edge : children)
    visit(edge);
}

void SequenceNode::describeBody(std::string& out, int depth, std::set<const Node*>& seen) const {
  describeEdges(children, out, depth, seen);
}

void SequenceNode::carryFrom(const Node& old) {
  Node::carryFrom(old);
  const auto& previous = static_cast<const SequenceNode&>(old);
  index = 0;
  started = false;
  if (previous.index >= previous.children.size()) return;
  const std::string& at = previous.children[previous.index].node->name;
  for (std::size_t i = 0; i < children.size(); ++i) {
    if (children[i].node->name == at) {
      index = i;
      started = previous.started;
      return;
    }
  }
}

Capability SequenceNode::computeCapability(TickState& state, const Goal& g) {
  const bool running = runningInto(state.tick) || lastTick == state.tick;
  std::size_t i = running ? index : 0;
  if (running && started && i < children.size()) return children[i].node->capability(state, g);
  for (; i < children.size(); ++i) {
    if (children[i].gate(state, g)) return children[i].node->capability(state, g);
    if (onFalse != OnFalse::Skip) break;
  }
  return {0.0, 1.0};
}

void SequenceNode::enter(TickState&) {
  index = 0;
  started = false;
}

Status SequenceNode::step(TickState& state, const Goal& g, std::size_t traceIndex) {
  while (index < children.size()) {
    Edge& edge = children[index];
    if (!started) {
      if (!edge.gate(state, g)) {
        if (onFalse == OnFalse::Wait) {
          state.note(traceIndex,
                     [&] { return std::string("waiting for the precondition of " + edge.node->name); });
          return Status::Running;
        }
        if (onFalse == OnFalse::Fail) {
          state.note(traceIndex,
                     [&] { return std::string("precondition of " + edge.node->name + " false"); });
          return Status::Failure;
        }
        state.note(traceIndex, [&] { return std::string("skipped " + edge.node->name); });
        ++index;
        continue;
      }
      started = true;
    }
    const Status status = edge.node->run(state, g);
    if (status != Status::Success) return status;
    ++index;
    started = false;
  }
  index = 0;
  return Status::Success;
}

bool SequenceNode::childCommitted(std::uint64_t tick) const {
  if (index >= children.size()) return false;
  const Node& node = *children[index].node;
  return node.committed && node.lastTick == tick;
}

// ---- LoopNode ----

std::string LoopNode::header() const {
  std::string out = Node::header();
  if (!whileExpr.empty()) out += " while=\"" + whileExpr.text() + "\"";
  if (duration > 0) out += " duration=" + formatValue(duration) + "s";
  if (count > 0) out += " count=" + std::to_string(count);
  return out;
}

void LoopNode::describeBody(std::string& out, int depth, std::set<const Node*>& seen) const {
  child.node->describe(out, depth, seen, &child);
}

void LoopNode::carryFrom(const Node& old) {
  Node::carryFrom(old);
  const auto& previous = static_cast<const LoopNode&>(old);
  startTime = previous.startTime;
  iterations = previous.iterations;
}

Capability LoopNode::computeCapability(TickState& state, const Goal& g) {
  if (!whileExpr.eval(state.context, g) || !child.gate(state, g)) return {0.0, 1.0};
  return child.node->capability(state, g);
}

void LoopNode::enter(TickState& state) {
  startTime = state.now;
  iterations = 0;
}

Status LoopNode::step(TickState& state, const Goal& g, std::size_t traceIndex) {
  if (!whileExpr.eval(state.context, g) || !child.gate(state, g)) {
    state.note(traceIndex, [&] {
      return std::string("precondition false after " + std::to_string(iterations) + " iterations");
    });
    return Status::Success;
  }
  if (duration > 0 && state.now - startTime >= duration) {
    state.note(traceIndex,
               [&] { return std::string("time is up after " + std::to_string(iterations) + " iterations"); });
    return Status::Success;
  }
  const Status status = child.node->run(state, g);
  if (status == Status::Failure) return status;
  if (status == Status::Success) {
    ++iterations;
    if (count > 0 && iterations >= count) {
      state.note(traceIndex,
                 [&] { return std::string("done " + std::to_string(iterations) + " iterations"); });
      return Status::Success;
    }
    state.note(traceIndex, [&] { return std::string("iteration " + std::to_string(iterations) + " done"); });
  }
  return Status::Running;
}

bool LoopNode::childCommitted(std::uint64_t tick) const {
  return child.node->committed && child.node->lastTick == tick;
}

// ---- PriorityNode ----

std::string PriorityNode::header() const {
  std::string out = Node::header();
  if (preemptCommitted) out += " preempt=always";
  return out;
}

void PriorityNode::forEachEdge(const std::function<void(Edge&)>& visit) {
  for (Edge& edge : children)
    visit(edge);
}

void PriorityNode::describeBody(std::string& out, int depth, std::set<const Node*>& seen) const {
  describeEdges(children, out, depth, seen);
}

void PriorityNode::carryFrom(const Node& old) {
  Node::carryFrom(old);
  const auto& previous = static_cast<const PriorityNode&>(old);
  current = -1;
  if (previous.current < 0) return;
  const std::string& at = previous.children[static_cast<std::size_t>(previous.current)].node->name;
  for (std::size_t i = 0; i < children.size(); ++i) {
    if (children[i].node->name == at) current = static_cast<int>(i);
  }
}

Capability PriorityNode::computeCapability(TickState& state, const Goal& g) {
  for (Edge& edge : children) {
    if (edge.gate(state, g)) return edge.node->capability(state, g);
  }
  return {0.0, 1.0};
}

void PriorityNode::enter(TickState&) {
  current = -1;
}

Status PriorityNode::step(TickState& state, const Goal& g, std::size_t traceIndex) {
  int first = -1;
  for (std::size_t i = 0; i < children.size(); ++i) {
    if (children[i].gate(state, g)) {
      first = static_cast<int>(i);
      break;
    }
  }
  int chosen = first;
  if (current >= 0 && current != first) {
    const Node& running = *children[static_cast<std::size_t>(current)].node;
    const bool stillRunning = running.runningInto(state.tick) ||
                              (running.lastTick == state.tick && running.lastStatus == Status::Running);
    if (stillRunning) {
      const bool higher = first >= 0 && first < current;
      if (running.committedAt(state.tick) && !(higher && preemptCommitted)) {
        chosen = current;
        state.note(traceIndex, [&] { return std::string("kept committed " + running.name); });
      } else if (higher) {
        state.note(traceIndex, [&] {
          return std::string(children[static_cast<std::size_t>(first)].node->name + " preempted " +
                             running.name);
        });
      } else {
        state.note(traceIndex, [&] {
          return std::string(
              "precondition of " + running.name + " false" +
              (first >= 0 ? ", switched to " + children[static_cast<std::size_t>(first)].node->name : ""));
        });
      }
    }
  }
  current = chosen;
  if (chosen < 0) {
    state.note(traceIndex, [&] { return std::string("no child's precondition holds"); });
    return Status::Failure;
  }
  return children[static_cast<std::size_t>(chosen)].node->run(state, g);
}

bool PriorityNode::childCommitted(std::uint64_t tick) const {
  if (current < 0) return false;
  const Node& node = *children[static_cast<std::size_t>(current)].node;
  return node.committed && node.lastTick == tick;
}

}  // namespace roost::behavior::detail
