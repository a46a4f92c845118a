#pragma once
// The recorded rcssserver3d messages in test/data/rcssserver3d/ (one message per line), for every suite.

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace roost::test {

inline std::vector<std::string> recordedLines(const std::string& name) {
  const std::string path = std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/" + name;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

}  // namespace roost::test
