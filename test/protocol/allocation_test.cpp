// A warmed PerceptionParser fed the same Perception allocates nothing (counted through operator new).
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "fixtures.hpp"
#include "roost/protocol/perception_codec.hpp"

namespace {
std::atomic<std::size_t> gAllocations{0};
}

void* operator new(std::size_t size) {
  ++gAllocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace roost::protocol {
namespace {

TEST(PerceptionAllocation, NoneOnceWarmedUp) {
  const auto lines = test::readLines("server_to_agent.txt");
  PerceptionParser parser;
  Perception p;
  const std::size_t cold = gAllocations.load();
  for (int round = 0; round < 2; ++round) {
    for (const auto& line : lines)
      ASSERT_TRUE(parser.parse(line, p));
  }
  EXPECT_GT(gAllocations.load() - cold, 0u);  // the counter does count: warming up allocates
  const std::size_t before = gAllocations.load();
  std::size_t players = 0;
  for (const auto& line : lines) {
    ASSERT_TRUE(parser.parse(line, p));
    players += p.vision ? p.vision->players.size() : 0;
  }
  EXPECT_EQ(gAllocations.load() - before, 0u);
  EXPECT_GT(players, 300u);  // the loop did real work
}

}  // namespace
}  // namespace roost::protocol
