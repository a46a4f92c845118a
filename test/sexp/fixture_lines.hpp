#pragma once
// Reads the recorded messages (one per line) from test/data/rcssserver3d.

#include "../common/recorded_messages.hpp"

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace roost::sexp::test {

inline std::vector<std::string> fixtureLines(const std::string& name) {
  return roost::test::recordedLines(name);
}

}  // namespace roost::sexp::test
