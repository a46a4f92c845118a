#pragma once
// Compiled predicate expressions: registered predicate names combined with and/or/not and parentheses
// (also written &&, ||, !), plus the constants true and false. The language of a tree's when/goal/while
// attributes; public so that other layers (the strategy's play conditions) can compile expressions over a
// Registry of their own predicates and evaluate them on a Context of their own.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "roost/behavior/registry.hpp"

namespace roost::behavior {

namespace detail {
class ExpressionParser;
}

class Expression {
 public:
  bool empty() const { return ops_.empty(); }
  const std::string& text() const { return text_; }
  // An empty expression is true.
  bool eval(const Context& context, const Goal& goal) const {
    return ops_.empty() || evalAt(static_cast<int>(ops_.size()) - 1, context, goal);
  }

  // Parses `text`; on error returns nullopt and sets `error` ("unknown predicate 'x' at column 5 ...").
  static std::optional<Expression> parse(std::string_view text, const Registry& registry, std::string& error);

  inline static constexpr int kMaxNesting = 32;
  // Evaluation recurses over the terms; a bound keeps a hostile file from exhausting the stack.
  inline static constexpr std::size_t kMaxOps = 256;

 private:
  struct Op {
    enum class Kind : std::uint8_t { Predicate, Not, And, Or, True, False } kind;
    const PredicateInfo* predicate = nullptr;
    int a = -1, b = -1;
  };
  bool evalAt(int index, const Context& context, const Goal& goal) const;

  friend class detail::ExpressionParser;
  std::string text_;
  std::vector<Op> ops_;  // post-order: the root is the last op
};

}  // namespace roost::behavior
