#pragma once
// The recorded rcssserver3d messages in test/data/rcssserver3d/ (one message per line), for every suite.

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace roost::test {

// Every line of a file; throws naming the file when it cannot be opened.
inline std::vector<std::string> fileLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

inline std::vector<std::string> recordedLines(const std::string& name) {
  return fileLines(std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/" + name);
}

}  // namespace roost::test
