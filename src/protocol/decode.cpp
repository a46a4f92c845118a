#include "roost/protocol/decode.hpp"

#include <string>

#include "roost/protocol/json.hpp"
#include "roost/protocol/perception_codec.hpp"

namespace roost::protocol {

std::size_t decodeMessages(std::istream& in, std::ostream& out, std::ostream& err) {
  PerceptionParser parser;
  Perception perception;
  std::size_t failed = 0;
  std::size_t lineNumber = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const bool ok = parser.parse(line, perception);
    for (const auto& w : parser.report().warnings) {
      err << lineNumber << ':' << w.offset << ": warning: " << w.message << '\n';
    }
    if (!ok) {
      const Issue& e = *parser.report().error;
      err << lineNumber << ':' << e.offset << ": error: " << e.message << '\n';
      ++failed;
      continue;
    }
    out << perceptionToJson(perception) << '\n';
  }
  return failed;
}

}  // namespace roost::protocol
