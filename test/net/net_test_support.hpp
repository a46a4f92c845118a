#pragma once
// Shared by the net test files.

#include <chrono>
#include <cstdint>
#include <string>

#include "roost/net/frame.hpp"

namespace roost::net::test {

// Bounds only for how long a broken build may hang; nothing asserts on time.
inline constexpr std::chrono::seconds kPatience{10};

// The 4-byte big-endian length prefix as raw bytes.
inline std::string rawHeader(std::uint32_t length) {
  const auto h = frameHeader(length);
  return std::string(h.data(), h.size());
}

}  // namespace roost::net::test
