#pragma once
// A problem found in an XML file, named by file and line; every reader of the project's XML files reports
// through this type (collected or thrown; the behavior engine's Diagnostic is this type).

#include <functional>
#include <string>
#include <vector>

namespace roost::xml {

struct Problem {
  std::string file;
  int line = 0;  // 0 when the problem is not tied to a line (e.g. the file cannot be read)
  std::string message;
  bool warning = false;

  // "FILE:LINE: error: MESSAGE" ("FILE: error: MESSAGE" without a line; "warning: " for a warning).
  std::string str() const;
};

// All problems, one per line.
std::string format(const std::vector<Problem>& problems);
bool hasErrors(const std::vector<Problem>& problems);

// Where problems go. A sink may throw: the xml functions never call it from inside libxml2.
using Report = std::function<void(Problem)>;
// A report that appends every problem to `out` (which must outlive it).
Report collectInto(std::vector<Problem>& out);

}  // namespace roost::xml
