#pragma once
// Typed attributes of one file's elements, every problem reported as "FILE:LINE: message" through a
// Report. What happens then is the caller's style: the strategy collects Diagnostics and goes on (the
// functions return nullopt or the fallback after reporting), the agent's configuration throws on the first.
//
//   xml::Reader r(file, [&](xml::Problem p) { problems.push_back(std::move(p)); });
//   r.allowOnly(node, {"x", "y", "fast"});
//   double x = r.requiredNumber(node, "x", -15, 15);
//   double y = r.number(node, "y", -10, 10).value_or(0);
//   bool fast = r.boolean(node, "fast").value_or(false);

#include <libxml/tree.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "roost/xml/problem.hpp"

namespace roost::xml {

class Reader {
 public:
  Reader(std::string file, Report report) : file_(std::move(file)), report_(std::move(report)) {}

  const std::string& file() const { return file_; }
  // A problem at the node's line.
  void error(const xmlNode* node, std::string message) const;
  void warning(const xmlNode* node, std::string message) const;
  // A problem at a line remembered from an earlier walk (0: the whole file).
  void errorAt(int line, std::string message) const;

  // An error for every attribute not in `allowed`, naming the allowed ones.
  void allowOnly(const xmlNode* node, std::initializer_list<std::string_view> allowed) const;

  // The text; an error when missing or empty (then "").
  std::string required(const xmlNode* node, const char* attr) const;
  // Absent: nullopt without a problem. Present but not a finite number within [lo, hi] (spaces around it
  // allowed): an error, then nullopt.
  std::optional<double> number(const xmlNode* node, const char* attr, double lo, double hi) const;
  // As number(), and an error when absent; `lo` after any error.
  double requiredNumber(const xmlNode* node, const char* attr, double lo, double hi) const;
  // Whole numbers within [lo, hi], as number().
  std::optional<int> integer(const xmlNode* node, const char* attr, int lo, int hi) const;
  int requiredInteger(const xmlNode* node, const char* attr, int lo, int hi) const;
  // "true" or "false", as number().
  std::optional<bool> boolean(const xmlNode* node, const char* attr) const;

 private:
  void missing(const xmlNode* node, const char* attr) const;
  template <typename T>
  std::optional<T> ranged(const xmlNode* node, const char* attr, T lo, T hi, const char* expected) const;
  template <typename T>
  T requiredRanged(const xmlNode* node, const char* attr, T lo, T hi, const char* expected) const;

  std::string file_;
  Report report_;
};

}  // namespace roost::xml
