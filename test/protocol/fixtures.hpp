#pragma once
// The recorded messages and their index files from test/data/rcssserver3d.

#include "../common/recorded_messages.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace roost::protocol::test {

inline std::vector<std::string> readLines(const std::string& name) {
  return roost::test::recordedLines(name);
}

// Rows of a .index.tsv, header removed, each split at tabs.
inline std::vector<std::vector<std::string>> readIndex(const std::string& name) {
  std::vector<std::vector<std::string>> rows;
  const auto lines = readLines(name);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(lines[i]);
    for (std::string cell; std::getline(ss, cell, '\t');)
      cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace roost::protocol::test
