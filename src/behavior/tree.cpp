#include "roost/behavior/tree.hpp"

#include <functional>
#include <set>

#include "nodes.hpp"

namespace roost::behavior {

using detail::Node;

Tree::Tree(std::unique_ptr<detail::TreeData> data) : data_(std::move(data)) {}
Tree::~Tree() = default;

Status Tree::tick(Context& context, double now, Trace* trace) {
  ++data_->ticks;
  context.time = now;
  if (trace != nullptr) {
    trace->clear();
    trace->tick = data_->ticks;
    trace->time = now;
  }
  detail::TickState state{context, now, data_->ticks, trace};
  return data_->root->run(state, data_->rootGoal);
}

const std::string& Tree::rootName() const {
  return data_->rootName;
}
const std::string& Tree::sourceName() const {
  return data_->source;
}
std::size_t Tree::nodeCount() const {
  return data_->nodes.size();
}
std::uint64_t Tree::ticks() const {
  return data_->ticks;
}

bool Tree::contains(std::string_view name) const {
  return data_->byName.count(name) != 0;
}

std::vector<std::string> Tree::names() const {
  std::vector<std::string> out;
  for (const auto& [name, node] : data_->byName)
    out.push_back(name);
  return out;
}

bool Tree::isCommitted(std::string_view name) const {
  auto it = data_->byName.find(name);
  return it != data_->byName.end() && it->second->committed && it->second->lastTick == data_->ticks;
}

bool Tree::ranLastTick(std::string_view name) const {
  auto it = data_->byName.find(name);
  return it != data_->byName.end() && data_->ticks > 0 && it->second->lastTick == data_->ticks;
}

std::vector<std::string> Tree::committedNames() const {
  std::vector<std::string> out;
  for (const auto& [name, node] : data_->byName) {
    if (node->committed && node->lastTick == data_->ticks) out.push_back(name);
  }
  return out;
}

std::vector<std::string> Tree::activeNames() const {
  std::vector<std::string> out;
  if (data_->ticks == 0) return out;
  std::set<const Node*> seen;
  std::function<void(const Node&)> visit = [&](const Node& node) {
    if (node.lastTick != data_->ticks || !seen.insert(&node).second) return;
    out.push_back(node.name);
    node.forEachChild(visit);
  };
  visit(*data_->root);
  return out;
}

std::string Tree::describe() const {
  std::string out;
  std::set<const Node*> seen;
  data_->root->describe(out, 0, seen, nullptr);
  return out;
}

std::string Tree::signature(std::string_view name) const {
  auto it = data_->byName.find(name);
  return it == data_->byName.end() ? std::string() : it->second->signature();
}

std::vector<std::string> Tree::carryStateFrom(const Tree& old) {
  std::vector<std::string> kept;
  data_->ticks = old.data_->ticks;
  for (auto& [name, node] : data_->byName) {
    auto it = old.data_->byName.find(name);
    if (it == old.data_->byName.end() || it->second->kind != node->kind) continue;
    node->carryFrom(*it->second);
    if (node->committed && node->lastTick == data_->ticks) kept.push_back(name);
  }
  return kept;
}

}  // namespace roost::behavior
