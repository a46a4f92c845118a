#pragma once
// A problem found in an XML file, named by file and line; every reader of the project's XML files reports
// through this type (collected, thrown, or turned into the behavior engine's Diagnostic).

#include <functional>
#include <string>

namespace roost::xml {

struct Problem {
  std::string file;
  int line = 0;  // 0 when the problem is not tied to a line (e.g. the file cannot be read)
  std::string message;
  bool warning = false;

  // "FILE:LINE: message" ("FILE: message" without a line; "warning: " before a warning's message).
  std::string str() const;
};

// Where problems go. A sink may throw: the xml functions never call it from inside libxml2.
using Report = std::function<void(Problem)>;

}  // namespace roost::xml
