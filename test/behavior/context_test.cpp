// Context: typed access to what the caller binds, read-only when bound as const.
#include <gtest/gtest.h>

#include "roost/behavior/context.hpp"
#include "roost/behavior/goal.hpp"

namespace roost::behavior {
namespace {

struct WorldView {
  double ball = 1.5;
};
struct Requests {
  int walk = 0;
};

TEST(ContextTest, GetReturnsTheBoundObjects) {
  WorldView world;
  Requests requests;
  Context c;
  c.bind(static_cast<const WorldView&>(world)).bind(requests);
  EXPECT_EQ(c.get<const WorldView>().ball, 1.5);
  c.get<Requests>().walk = 3;
  EXPECT_EQ(requests.walk, 3);
  EXPECT_EQ(&c.get<const Requests>(), &requests);  // a mutable binding is also readable as const
  EXPECT_EQ(c.find<WorldView>(), nullptr);         // a const binding is not writable
}

TEST(ContextTest, MissingBindingsAreNullOrThrow) {
  Context c;
  EXPECT_EQ(c.find<Requests>(), nullptr);
  EXPECT_THROW(c.get<Requests>(), std::logic_error);
}

TEST(ContextTest, RebindingReplaces) {
  Requests a, b;
  Context c;
  c.bind(a);
  c.bind(b);
  EXPECT_EQ(&c.get<Requests>(), &b);
}

TEST(GoalTest, ArgumentsByName) {
  const GoalArg args[] = {{"x", 3.0}, {"y", -1.0}};
  Goal g{"at_target", args};
  EXPECT_TRUE(g.has("y"));
  EXPECT_FALSE(g.has("z"));
  EXPECT_EQ(g.arg("x", 0.0), 3.0);
  EXPECT_EQ(g.arg("z", 7.0), 7.0);
}

}  // namespace
}  // namespace roost::behavior
