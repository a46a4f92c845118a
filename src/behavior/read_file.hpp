#pragma once
// Reads a whole tree or class file, or says why it cannot be read, as a diagnostic without a line.

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "roost/behavior/diagnostic.hpp"

namespace roost::behavior::detail {

inline std::optional<std::string> readWholeFile(const std::string& path,
                                                std::vector<Diagnostic>& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.push_back({path, 0, std::string("cannot read the file: ") + std::strerror(errno), false});
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace roost::behavior::detail
