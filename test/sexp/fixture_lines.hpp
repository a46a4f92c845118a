#pragma once
// Reads the recorded messages (one per line) from test/data/rcssserver3d.

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace roost::sexp::test {

inline std::vector<std::string> fixtureLines(const std::string& name) {
  const std::string path = std::string(ROOST_TEST_DATA_DIR) + "/rcssserver3d/" + name;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

}  // namespace roost::sexp::test
