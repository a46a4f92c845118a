#pragma once
// Shared pieces of the perception and action parsers: reading fixed-shape sub-expressions with an Issue
// (offset + what was wrong) for anything that does not fit.

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "roost/protocol/diagnostics.hpp"
#include "roost/sexp/document.hpp"

namespace roost::protocol::detail {

using sexp::Expr;
using Problem = std::optional<Issue>;

inline Issue issueAt(Expr at, std::string message) {
  return Issue{at.offset(), std::move(message)};
}

// 'text', cut at 40 bytes. (Built with append: gcc 12 warns falsely on "'" + std::string(...).)
inline std::string quoted(std::string_view s) {
  std::string q(1, '\'');
  q.append(s.substr(0, 40)).push_back('\'');
  return q;
}

// The error paths build messages; kept out of line (and cold) so that the checks themselves inline into
// the readers, which run for every number of every message.
[[gnu::noinline, gnu::cold]] inline Issue numberIssue(Expr atom, std::string_view context,
                                                      std::string_view kind, std::string_view error) {
  if (!atom.isAtom()) return issueAt(atom, std::string(context) + ": expected " + std::string(kind));
  return issueAt(atom, std::string(context) + ": " + quoted(atom.text()) + " " + std::string(error));
}

[[gnu::noinline, gnu::cold]] inline Issue arityIssue(Expr list, std::size_t elements,
                                                     std::string_view context) {
  return issueAt(list, std::string(context) + ": expected " + std::to_string(elements - 1) + " value" +
                           (elements == 2 ? "" : "s") + ", found " + std::to_string(list.size() - 1));
}

[[gnu::noinline, gnu::cold]] inline Issue nameIssue(Expr atom, std::string_view context) {
  return issueAt(atom, std::string(context) + ": expected a name");
}

[[gnu::noinline, gnu::cold]] inline Issue taggedIssue(Expr e, std::string_view context) {
  return issueAt(e, std::string(context) + ": expected a (name ...) element");
}

// The value of a number atom; context names the enclosing element for the message ("HJ (ax)").
inline Problem readNumber(Expr atom, std::string_view context, double& out) {
  if (!atom.isAtom()) return numberIssue(atom, context, "a number", {});
  const auto r = sexp::parseDouble(atom.text());
  if (!r) return numberIssue(atom, context, "a number", r.error);
  out = r.value;
  return {};
}

inline Problem readInt(Expr atom, std::string_view context, int& out) {
  if (!atom.isAtom()) return numberIssue(atom, context, "an integer", {});
  const auto r = sexp::parseInt(atom.text());
  if (!r) return numberIssue(atom, context, "an integer", r.error);
  out = r.value;
  return {};
}

inline Problem checkArity(Expr list, std::size_t elements, std::string_view context) {
  if (list.size() == elements) return {};
  return arityIssue(list, elements, context);
}

// (head v1 ... vn): n numbers.
inline Problem readNumbers(Expr list, std::string_view context, double* out, std::size_t n) {
  if (auto p = checkArity(list, n + 1, context)) return p;
  Expr e = list.first().next();
  for (std::size_t i = 0; i < n; ++i, e = e.next()) {
    if (auto p = readNumber(e, context, out[i])) return p;
  }
  return {};
}

// (head ATOM): the atom.
inline Problem readName(Expr list, std::string_view context, std::string_view& out) {
  if (auto p = checkArity(list, 2, context)) return p;
  const Expr a = list[1];
  if (!a.isAtom()) return nameIssue(a, context);
  out = a.text();
  return {};
}

// A direct child that should be a list with an atom head, e.g. (n hj1) inside (HJ ...).
inline Problem expectTagged(Expr e, std::string_view context) {
  if (e.isList() && !e.head().empty()) return {};
  return taggedIssue(e, context);
}

}  // namespace roost::protocol::detail
