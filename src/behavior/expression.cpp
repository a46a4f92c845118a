#include "roost/behavior/expression.hpp"

#include <cctype>

namespace roost::behavior {

bool Expression::evalAt(int index, const Context& context, const Goal& goal) const {
  const Op& op = ops_[static_cast<std::size_t>(index)];
  switch (op.kind) {
    case Op::Kind::Predicate:
      return op.predicate->fn(context, goal);
    case Op::Kind::Not:
      return !evalAt(op.a, context, goal);
    case Op::Kind::And:
      return evalAt(op.a, context, goal) && evalAt(op.b, context, goal);
    case Op::Kind::Or:
      return evalAt(op.a, context, goal) || evalAt(op.b, context, goal);
    case Op::Kind::True:
      return true;
    case Op::Kind::False:
      return false;
  }
  return false;
}

namespace detail {

class ExpressionParser {
 public:
  ExpressionParser(std::string_view text, const Registry& registry, Expression& out)
      : text_(text), registry_(registry), out_(out) {}

  bool parse(std::string& error) {
    next();
    if (token_ == Token::End) return fail("empty expression", error);
    if (!parseOr(0, error)) return false;
    if (token_ != Token::End) return fail("unexpected '" + std::string(word_) + "'", error);
    if (tooLong_) {
      error = "expression has more than " + std::to_string(Expression::kMaxOps) + " terms";
      return false;
    }
    return true;
  }

 private:
  enum class Token { End, Name, And, Or, Not, Open, Close, Bad };

  bool fail(const std::string& what, std::string& error) {
    if (error.empty()) error = what + " at column " + std::to_string(column_ + 1);
    return false;
  }

  void next() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
      ++pos_;
    column_ = pos_;
    if (pos_ >= text_.size()) {
      token_ = Token::End;
      word_ = {};
      return;
    }
    const char c = text_[pos_];
    auto symbol = [&](Token t, std::size_t length) {
      token_ = t;
      word_ = text_.substr(pos_, length);
      pos_ += length;
    };
    if (c == '(') return symbol(Token::Open, 1);
    if (c == ')') return symbol(Token::Close, 1);
    if (c == '!') return symbol(Token::Not, 1);
    if (text_.substr(pos_, 2) == "&&") return symbol(Token::And, 2);
    if (text_.substr(pos_, 2) == "||") return symbol(Token::Or, 2);
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t end = pos_;
      while (end < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[end])) || text_[end] == '_' ||
              text_[end] == '.' || text_[end] == '-' || text_[end] == ':')) {
        ++end;
      }
      word_ = text_.substr(pos_, end - pos_);
      pos_ = end;
      token_ = word_ == "and"   ? Token::And
               : word_ == "or"  ? Token::Or
               : word_ == "not" ? Token::Not
                                : Token::Name;
      return;
    }
    symbol(Token::Bad, 1);
  }

  int add(Expression::Op op) {
    if (out_.ops_.size() >= Expression::kMaxOps) tooLong_ = true;
    out_.ops_.push_back(op);
    return static_cast<int>(out_.ops_.size()) - 1;
  }

  bool parseOr(int depth, std::string& error) {
    if (!parseAnd(depth, error)) return false;
    while (token_ == Token::Or) {
      const int left = static_cast<int>(out_.ops_.size()) - 1;
      next();
      if (!parseAnd(depth, error)) return false;
      add({Expression::Op::Kind::Or, nullptr, left, static_cast<int>(out_.ops_.size()) - 1});
    }
    return true;
  }

  bool parseAnd(int depth, std::string& error) {
    if (!parseUnary(depth, error)) return false;
    while (token_ == Token::And) {
      const int left = static_cast<int>(out_.ops_.size()) - 1;
      next();
      if (!parseUnary(depth, error)) return false;
      add({Expression::Op::Kind::And, nullptr, left, static_cast<int>(out_.ops_.size()) - 1});
    }
    return true;
  }

  bool parseUnary(int depth, std::string& error) {
    if (depth > Expression::kMaxNesting) return fail("expression nested too deeply", error);
    switch (token_) {
      case Token::Not: {
        next();
        if (!parseUnary(depth + 1, error)) return false;
        add({Expression::Op::Kind::Not, nullptr, static_cast<int>(out_.ops_.size()) - 1, -1});
        return true;
      }
      case Token::Open: {
        next();
        if (!parseOr(depth + 1, error)) return false;
        if (token_ != Token::Close) return fail("missing ')'", error);
        next();
        return true;
      }
      case Token::Name: {
        if (word_ == "true" || word_ == "false") {
          add({word_ == "true" ? Expression::Op::Kind::True : Expression::Op::Kind::False, nullptr, -1, -1});
        } else {
          const PredicateInfo* predicate = registry_.findPredicate(word_);
          if (predicate == nullptr) return fail("unknown predicate '" + std::string(word_) + "'", error);
          add({Expression::Op::Kind::Predicate, predicate, -1, -1});
        }
        next();
        return true;
      }
      case Token::End:
        return fail("expression ends where a predicate name was expected", error);
      default:
        return fail("expected a predicate name, 'not' or '(' but found '" + std::string(word_) + "'", error);
    }
  }

  std::string_view text_;
  const Registry& registry_;
  Expression& out_;
  std::size_t pos_ = 0;
  std::size_t column_ = 0;
  Token token_ = Token::End;
  std::string_view word_;
  bool tooLong_ = false;
};

}  // namespace detail

std::optional<Expression> Expression::parse(std::string_view text, const Registry& registry,
                                            std::string& error) {
  Expression expression;
  expression.text_ = std::string(text);
  detail::ExpressionParser parser(text, registry, expression);
  error.clear();
  if (!parser.parse(error)) return std::nullopt;
  return expression;
}

}  // namespace roost::behavior
