#pragma once
// The names the XML may use: leaf types (C++ classes with declared parameters) and predicates (named
// conditions over the context, used in `when`, `while` and `goal` expressions). Trees keep pointers into
// the registry: it must outlive every tree loaded with it.

#include <algorithm>
#include <concepts>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "roost/behavior/context.hpp"
#include "roost/behavior/goal.hpp"
#include "roost/behavior/leaf.hpp"
#include "roost/behavior/params.hpp"

namespace roost::behavior {

using PredicateFn = std::function<bool(const Context&, const Goal&)>;

struct PredicateInfo {
  std::string name;
  std::string help;
  PredicateFn fn;
};

struct LeafTypeInfo {
  std::string name;
  std::string help;
  std::vector<ParamDef> params;
  std::function<std::unique_ptr<Leaf>()> make;

  const ParamDef* findParam(std::string_view param) const;
};

// Attributes every node element has; a leaf parameter may not use these names.
bool isReservedAttribute(std::string_view name);

// Declares the parameters of one leaf type: registry.leaf<Walk>("walk").param("speed", &Walk::speed,
// Num().def(1).unit("m/s")).
template <class T>
class LeafRegistration {
 public:
  explicit LeafRegistration(LeafTypeInfo& info) : info_(&info) {}

  LeafRegistration& param(std::string name, double T::*member, Num spec) {
    ParamDef def = base(std::move(name), ParamType::Number, spec.helpText);
    if (spec.defaultValue) def.def = *spec.defaultValue;
    def.min = spec.min;
    def.max = spec.max;
    def.unit = std::move(spec.unitName);
    def.assign = [member](Leaf& leaf, const ParamValue& v) {
      static_cast<T&>(leaf).*member = std::get<double>(v);
    };
    return add(std::move(def));
  }

  template <std::integral M>
  requires(!std::same_as<M, bool>) LeafRegistration& param(std::string name, M T::*member, Int spec) {
    ParamDef def = base(std::move(name), ParamType::Integer, spec.helpText);
    if (spec.defaultValue) def.def = *spec.defaultValue;
    def.min = static_cast<double>(std::max<std::int64_t>(spec.min, std::numeric_limits<M>::min()));
    def.max = static_cast<double>(std::min<std::int64_t>(spec.max, std::numeric_limits<M>::max()));
    def.unit = std::move(spec.unitName);
    def.assign = [member](Leaf& leaf, const ParamValue& v) {
      static_cast<T&>(leaf).*member = static_cast<M>(std::get<std::int64_t>(v));
    };
    return add(std::move(def));
  }

  LeafRegistration& param(std::string name, bool T::*member, Bool spec) {
    ParamDef def = base(std::move(name), ParamType::Boolean, spec.helpText);
    if (spec.defaultValue) def.def = *spec.defaultValue;
    def.assign = [member](Leaf& leaf, const ParamValue& v) {
      static_cast<T&>(leaf).*member = std::get<bool>(v);
    };
    return add(std::move(def));
  }

  LeafRegistration& param(std::string name, std::string T::*member, Str spec) {
    ParamDef def = base(std::move(name), ParamType::String, spec.helpText);
    if (spec.defaultValue) def.def = *spec.defaultValue;
    def.choices = std::move(spec.choices);
    def.assign = [member](Leaf& leaf, const ParamValue& v) {
      static_cast<T&>(leaf).*member = std::get<std::string>(v);
    };
    return add(std::move(def));
  }

 private:
  static ParamDef base(std::string name, ParamType type, std::string help) {
    ParamDef def;
    def.name = std::move(name);
    def.type = type;
    def.help = std::move(help);
    return def;
  }

  LeafRegistration& add(ParamDef def) {
    if (isReservedAttribute(def.name) || info_->findParam(def.name) != nullptr) {
      throw std::invalid_argument("leaf type '" + info_->name + "': parameter name '" + def.name +
                                  "' is reserved or declared twice");
    }
    info_->params.push_back(std::move(def));
    return *this;
  }

  LeafTypeInfo* info_;
};

class Registry {
 public:
  // Registers leaf type T (default-constructible, derived from Leaf) under `type`. Throws
  // std::invalid_argument when the name is already taken.
  template <class T>
  requires std::derived_from<T, Leaf> && std::default_initializable<T> LeafRegistration<T> leaf(
      std::string type, std::string help = {}) {
    auto info = std::make_unique<LeafTypeInfo>();
    info->name = type;
    info->help = std::move(help);
    info->make = [] { return std::unique_ptr<Leaf>(new T()); };
    return LeafRegistration<T>(addLeaf(std::move(info)));
  }

  // Registers a predicate: fn(const Context&) or fn(const Context&, const Goal&) returning bool.
  template <class F>
  void predicate(std::string name, F fn, std::string help = {}) {
    if constexpr (std::is_invocable_r_v<bool, F&, const Context&, const Goal&>) {
      addPredicate(std::move(name), PredicateFn(std::move(fn)), std::move(help));
    } else {
      static_assert(std::is_invocable_r_v<bool, F&, const Context&>,
                    "a predicate is bool(const Context&) or bool(const Context&, const Goal&)");
      addPredicate(
          std::move(name),
          [f = std::move(fn)](const Context& c, const Goal&) { return static_cast<bool>(f(c)); },
          std::move(help));
    }
  }

  const LeafTypeInfo* findLeaf(std::string_view type) const;
  const PredicateInfo* findPredicate(std::string_view name) const;
  std::vector<std::string> leafTypes() const;
  std::vector<std::string> predicateNames() const;

  // Every leaf type with its parameters and every predicate, one per line (for --check and docs).
  std::string describe() const;

 private:
  LeafTypeInfo& addLeaf(std::unique_ptr<LeafTypeInfo> info);
  void addPredicate(std::string name, PredicateFn fn, std::string help);

  std::map<std::string, std::unique_ptr<LeafTypeInfo>, std::less<>> leaves_;
  std::map<std::string, std::unique_ptr<PredicateInfo>, std::less<>> predicates_;
};

}  // namespace roost::behavior
