#pragma once
// A problem found in a tree file, named by file and line.

#include <string>
#include <vector>

namespace roost::behavior {

struct Diagnostic {
  std::string file;
  int line = 0;  // 0 when the problem is not tied to a line (e.g. the file cannot be read)
  std::string message;
  bool warning = false;

  // "FILE:LINE: error: MESSAGE"
  std::string str() const;
};

// All diagnostics, one per line.
std::string format(const std::vector<Diagnostic>& diagnostics);
bool hasErrors(const std::vector<Diagnostic>& diagnostics);

}  // namespace roost::behavior
