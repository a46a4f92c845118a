#pragma once
// What one tick did, in pre-order: every node that ran (the active path), every candidate of a slot with its
// capability, who is committed, and notes saying why a choice changed. Filled only when a Trace is passed
// to Tree::tick, so an untraced tick costs nothing extra.

#include <cstdint>
#include <string>
#include <vector>

#include "roost/behavior/status.hpp"

namespace roost::behavior {

struct TraceEntry {
  enum class Kind : std::uint8_t {
    Node,       // a behavior that ran this tick (on the active path)
    Candidate,  // a slot candidate that was evaluated but not chosen
    Slot,       // a slot of a behavior's current step
  };
  Kind kind = Kind::Node;
  int depth = 0;
  std::string name;  // node name, or the slot's goal for a Slot
  std::string what;  // node kind or leaf type ("behavior", "leaf walk", "priority" ...)
  Status status = Status::Running;
  bool hasCapability = false;
  Capability capability;
  bool committed = false;
  std::string note;  // e.g. "step 2/3", "chose kick over dribble: 0.80 > 0.40", "preempted walk"
};

struct Trace {
  std::uint64_t tick = 0;
  double time = 0.0;
  std::vector<TraceEntry> entries;

  void clear();
  // One line: "#12 t=0.240 play[R s1/2]{slot(at_target){walk_fast[R C]=0.80 walk_slow=0.20} ...}"
  // [R|S|F] = status, C = committed, =v capability (~c confidence when below 1), "..." notes.
  std::string compact() const;
  // Indented, one entry per line, "*" marking the chosen candidate of each slot.
  std::string tree() const;
  // Only the notes (why choices changed), "name: note" joined by "; ". Empty when nothing changed.
  std::string changes() const;
};

}  // namespace roost::behavior
