#pragma once
// libxml2's complaints while an object of this class is alive, kept as Problems: the Report may throw,
// which must not happen inside libxml2's C code, so the caller reports them after libxml2 returned.

#include <libxml/xmlerror.h>

#include <string>
#include <vector>

#include "roost/xml/problem.hpp"

namespace roost::xml::detail {

class ErrorCollector {
 public:
  // Each message is `prefix` + libxml2's message, at libxml2's line.
  ErrorCollector(const std::string& file, std::string prefix);
  // Puts back whatever handler another part of the process had set.
  ~ErrorCollector();
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;

  // The handler, for libxml2 functions that take their own (data is the collector).
  static void handle(void* data, xmlErrorPtr error);

  std::vector<Problem> problems;

 private:
  const std::string& file_;
  std::string prefix_;
  xmlStructuredErrorFunc previous_;
  void* previousContext_;
};

// libxml2's parser set-up, once per process.
void initParser();

}  // namespace roost::xml::detail
