#pragma once
// What went wrong, and where, while decoding a message: a rejected message has an error; a message that
// was decoded with some parts skipped has warnings. Offsets are bytes into the message.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace roost::protocol {

struct Issue {
  std::size_t offset = 0;
  std::string message;

  std::string describe() const { return "byte " + std::to_string(offset) + ": " + message; }
};

struct ParseReport {
  std::optional<Issue> error;   // the message was rejected (a structural S-expression error)
  std::vector<Issue> warnings;  // parts skipped: unknown names, malformed perceptors or effectors

  bool ok() const { return !error.has_value(); }
  void clear() {
    error.reset();
    warnings.clear();
  }
};

}  // namespace roost::protocol
