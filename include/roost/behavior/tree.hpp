#pragma once
// A loaded behavior graph with its root and the run-time state of every node (current step, current choice
// of each slot, commitment). Build one with loadTreeFile/loadTreeString (loader.hpp).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "roost/behavior/context.hpp"
#include "roost/behavior/status.hpp"
#include "roost/behavior/trace.hpp"

namespace roost::behavior {

namespace detail {
struct TreeData;
}

class Tree {
 public:
  explicit Tree(std::unique_ptr<detail::TreeData> data);
  ~Tree();
  Tree(const Tree&) = delete;
  Tree& operator=(const Tree&) = delete;

  // One cycle: ticks the root. `now` is the simulation time in seconds (sets context.time; loops with a
  // duration measure it). When `trace` is given it is cleared and filled with this tick.
  Status tick(Context& context, double now, Trace* trace = nullptr);

  const std::string& rootName() const;
  const std::string& sourceName() const;
  std::size_t nodeCount() const;
  std::uint64_t ticks() const;  // ticks done so far (carried over by a reload)

  bool contains(std::string_view name) const;
  std::vector<std::string> names() const;
  // State as of the last tick.
  bool isCommitted(std::string_view name) const;
  bool ranLastTick(std::string_view name) const;
  std::vector<std::string> committedNames() const;
  std::vector<std::string> activeNames() const;  // nodes that ran in the last tick, pre-order

  // The graph from the root, indented, with kinds, parameters and expressions; a behavior placed under
  // several parents is written in full once and as "name (shared)" afterwards.
  std::string describe() const;

  // A canonical text of one node's definition (kind, attributes, parameters, children), to compare two
  // versions of a file; empty when the name is unknown.
  std::string signature(std::string_view name) const;

  // Takes over the run-time state of every node of `old` that exists here by name with the same kind (step
  // and choices by name, commitment, loop counters) and the tick count. Returns the names that stay
  // committed.
  std::vector<std::string> carryStateFrom(const Tree& old);

 private:
  std::unique_ptr<detail::TreeData> data_;
};

}  // namespace roost::behavior
