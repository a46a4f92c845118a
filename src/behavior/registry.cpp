#include "roost/behavior/registry.hpp"

#include <array>

namespace roost::behavior {

bool isReservedAttribute(std::string_view name) {
  static constexpr std::array<std::string_view, 6> reserved = {"name", "type",   "when",
                                                               "goal", "commit", "sicc"};
  for (std::string_view r : reserved) {
    if (r == name) return true;
  }
  return false;
}

const ParamDef* LeafTypeInfo::findParam(std::string_view param) const {
  for (const ParamDef& def : params) {
    if (def.name == param) return &def;
  }
  return nullptr;
}

LeafTypeInfo& Registry::addLeaf(std::unique_ptr<LeafTypeInfo> info) {
  if (info->name.empty() || leaves_.count(info->name) != 0) {
    throw std::invalid_argument("behavior::Registry: leaf type '" + info->name +
                                "' is empty or registered twice");
  }
  LeafTypeInfo& ref = *info;
  leaves_.emplace(info->name, std::move(info));
  return ref;
}

void Registry::addPredicate(std::string name, PredicateFn fn, std::string help) {
  if (name.empty() || name == "true" || name == "false" || name == "and" || name == "or" || name == "not" ||
      predicates_.count(name) != 0) {
    throw std::invalid_argument("behavior::Registry: predicate '" + name +
                                "' is a keyword or registered twice");
  }
  auto info = std::make_unique<PredicateInfo>(PredicateInfo{name, std::move(help), std::move(fn)});
  predicates_.emplace(std::move(name), std::move(info));
}

const LeafTypeInfo* Registry::findLeaf(std::string_view type) const {
  auto it = leaves_.find(type);
  return it == leaves_.end() ? nullptr : it->second.get();
}

const PredicateInfo* Registry::findPredicate(std::string_view name) const {
  auto it = predicates_.find(name);
  return it == predicates_.end() ? nullptr : it->second.get();
}

std::vector<std::string> Registry::leafTypes() const {
  std::vector<std::string> out;
  for (const auto& [name, info] : leaves_)
    out.push_back(name);
  return out;
}

std::vector<std::string> Registry::predicateNames() const {
  std::vector<std::string> out;
  for (const auto& [name, info] : predicates_)
    out.push_back(name);
  return out;
}

std::string Registry::describe() const {
  std::string out = "leaf types:\n";
  for (const auto& [name, info] : leaves_) {
    out += "  " + name + (info->help.empty() ? "" : " - " + info->help) + "\n";
    for (const ParamDef& def : info->params)
      out += "    " + def.describe() + "\n";
  }
  out += "predicates:\n";
  for (const auto& [name, info] : predicates_) {
    out += "  " + name + (info->help.empty() ? "" : " - " + info->help) + "\n";
  }
  return out;
}

}  // namespace roost::behavior
