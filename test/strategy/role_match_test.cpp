#include "roost/strategy/role_match.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "strategy_fixtures.hpp"

namespace roost::strategy {
namespace {

using testing::playFrom;
using testing::situationWith;

// Three field roles in two groups: the striker first, then two backs.
const char* kPlay = R"(<play name="p" attribute="attack">
  <state name="s"><match mode="always">
    <goalie task="keeper" x="-14" y="0"/>
    <group priority="1"><role name="striker" task="attacker" relative="ball" x="-0.2" y="0"/></group>
    <group priority="2">
      <role name="back_left" task="defender" x="-10" y="3"/>
      <role name="back_right" task="defender" x="-10" y="-3"/>
    </group>
  </match></state></play>)";

std::string roleOf(const RoleAssignment& a, int unum) {
  const auto* e = a.of(unum);
  return e ? e->role : "-";
}

TEST(RoleMatch, GoalieFixedAndGroupsInPriorityOrder) {
  const Play p = playFrom(kPlay);
  RoleMatcher m;
  // Robot 4 is nearest the ball; 2 is at the left back spot, 3 at the right one.
  const auto s = situationWith({{-14, 0}, {-9, 3}, {-9, -3}, {1, 0}}, {2, 0});
  const auto a = m.match(p.states[0].match, s, 1);
  EXPECT_EQ(roleOf(a, 1), "goalie");
  EXPECT_EQ(a.of(1)->task, "keeper");
  EXPECT_EQ(roleOf(a, 4), "striker");
  EXPECT_EQ(roleOf(a, 2), "back_left");
  EXPECT_EQ(roleOf(a, 3), "back_right");
  EXPECT_EQ(a.of(4)->target, Eigen::Vector2d(1.8, 0));  // 0.2 m behind the ball
  EXPECT_EQ(a.of(4)->task, "attacker");
}

TEST(RoleMatch, TheGoalieStaysGoalieEvenAtTheBall) {
  const Play p = playFrom(kPlay);
  RoleMatcher m;
  const auto s = situationWith({{2, 0}, {-9, 3}, {-9, -3}, {-5, 0}}, {2, 0});
  const auto a = m.match(p.states[0].match, s, 1);
  EXPECT_EQ(roleOf(a, 1), "goalie");
  EXPECT_EQ(roleOf(a, 4), "striker");
}

TEST(RoleMatch, AHigherPriorityGroupTakesItsBestRobotFirst) {
  const Play p = playFrom(kPlay);
  RoleMatcher m;
  // Robot 2 is both at the left back spot and nearest the ball: the striker (priority 1) gets it even
  // though the total distance would be smaller otherwise.
  const auto s = situationWith({{-14, 0}, {-9.5, 3}, {-9, -3}, {-3, 6}}, {-9, 3});
  const auto a = m.match(p.states[0].match, s, 1);
  EXPECT_EQ(roleOf(a, 2), "striker");
  EXPECT_EQ(roleOf(a, 3), "back_right");
  EXPECT_EQ(roleOf(a, 4), "back_left");
}

TEST(RoleMatch, AMissingRobotDropsTheLastRole) {
  const Play p = playFrom(kPlay);
  RoleMatcher m;
  // Only two field robots: back_right, the last role, is not played.
  const auto s = situationWith({{-14, 0}, {-10, -3}, {1, 0}}, {2, 0});
  const auto a = m.match(p.states[0].match, s, 1);
  EXPECT_EQ(roleOf(a, 3), "striker");
  EXPECT_EQ(roleOf(a, 2), "back_left");  // even though it stands on back_right's spot
  EXPECT_EQ(a.byRole("back_right"), nullptr);
  // No goalie present: the field robots still get the field roles, nobody becomes goalie.
  const auto noGoalie = situationWith({{-14, 0}, {-10, -3}, {1, 0}}, {2, 0});
  auto s2 = noGoalie;
  s2.teammates.erase(s2.teammates.begin());
  const auto b = m.match(p.states[0].match, s2, 1);
  EXPECT_EQ(b.byRole("goalie"), nullptr);
  EXPECT_EQ(roleOf(b, 3), "striker");
}

TEST(RoleMatch, MoreRobotsThanRolesLeavesTheFarthestWithout) {
  const Play p = playFrom(kPlay);
  RoleMatcher m;
  const auto s = situationWith({{-14, 0}, {-10, 3}, {-10, -3}, {1, 0}, {14, 9}}, {2, 0});
  const auto a = m.match(p.states[0].match, s, 1);
  EXPECT_EQ(a.of(5), nullptr);
  EXPECT_EQ(a.entries.size(), 4u);
}

TEST(RoleMatch, KeepHoldsPreviousRolesAndFillsTheRest) {
  const Play p = playFrom(kPlay);
  RoleMatcher m;
  const auto& item = p.states[0].match;
  auto s = situationWith({{-14, 0}, {-10, 3}, {-10, -3}, {1, 0}}, {2, 0});
  const auto first = m.match(item, s, 1);
  // The robots swap places: keep() does not re-match them.
  s.teammates[1].position = {1, 0};
  s.teammates[3].position = {-10, 3};
  const auto kept = m.keep(first, item, s, 1);
  EXPECT_EQ(roleOf(kept, 4), "striker");
  EXPECT_EQ(roleOf(kept, 2), "back_left");
  const auto fresh = m.match(item, s, 1);
  EXPECT_EQ(roleOf(fresh, 2), "striker");
  // The striker leaves: the last role (back_right) is dropped and its robot takes the striker's place.
  s.teammates.erase(s.teammates.begin() + 3);
  const auto after = m.keep(first, item, s, 1);
  EXPECT_EQ(roleOf(after, 2), "back_left");
  EXPECT_EQ(roleOf(after, 3), "striker");
  EXPECT_EQ(after.byRole("back_right"), nullptr);
}

// Within one group the match minimises the summed squared distance: compare with every permutation.
TEST(RoleMatch, OneGroupIsOptimal) {
  const Play p = playFrom(R"(<play name="p" attribute="attack"><state name="s"><match>
    <group><role name="a" task="t" x="0" y="0"/><role name="b" task="t" x="5" y="5"/>
           <role name="c" task="t" x="-5" y="2"/><role name="d" task="t" x="3" y="-6"/>
           <role name="e" task="t" x="-8" y="-1"/></group></match></state></play>)");
  const auto roles = p.states[0].match.orderedRoles();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-15, 15), y(-10, 10);
  RoleMatcher m;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector2d> pos{{-14, 0}};
    for (int i = 0; i < 5; ++i)
      pos.emplace_back(x(rng), y(rng));
    const auto s = situationWith(pos);
    const auto a = m.match(p.states[0].match, s, 1);
    double total = 0;
    for (const auto& e : a.entries) {
      if (e.role != "goalie")
        total += (s.teammates[static_cast<std::size_t>(e.unum - 1)].position - e.target).squaredNorm();
    }
    std::vector<int> perm(5);
    std::iota(perm.begin(), perm.end(), 0);
    double best = std::numeric_limits<double>::infinity();
    do {
      double t = 0;
      for (int i = 0; i < 5; ++i)
        t += (pos[static_cast<std::size_t>(i) + 1] -
              roles[static_cast<std::size_t>(perm[static_cast<std::size_t>(i)])]->target.offset)
                 .squaredNorm();
      best = std::min(best, t);
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_NEAR(total, best, 1e-9);
  }
}

// Robots 2 and 3 stand about equally far from the two backs' spots, and move a little each cycle: the
// optimal match swaps them every cycle (the flicker seen in session 3's matches). Preferring the role each
// robot holds keeps the first assignment, until one robot is clearly better placed for the other role.
TEST(RoleMatch, RematchPreferringHeldRolesDoesNotFlicker) {
  const Play p = playFrom(kPlay);
  const auto& item = p.states[0].match;
  RoleMatcher m;
  auto at = [](int cycle, double spread) {
    const double wobble = (cycle % 2 == 0 ? 1 : -1) * 0.1;
    return situationWith({{-14, 0}, {-10 + spread, wobble}, {-10 + spread, -wobble}, {1, 0}}, {2, 0});
  };
  RoleAssignment fresh = m.match(item, at(0, 0), 1);
  RoleAssignment held = m.rematch(fresh, RoleHysteresis{}, item, at(0, 0), 1);
  EXPECT_EQ(roleOf(held, 2), roleOf(fresh, 2));
  int freshChanges = 0, heldChanges = 0;
  for (int cycle = 1; cycle <= 20; ++cycle) {
    const auto s = at(cycle, 0);
    const auto nextFresh = m.match(item, s, 1);
    const auto nextHeld = m.rematch(held, RoleHysteresis{}, item, s, 1);
    freshChanges += roleOf(nextFresh, 2) != roleOf(fresh, 2);
    heldChanges += roleOf(nextHeld, 2) != roleOf(held, 2);
    EXPECT_EQ(roleOf(nextHeld, 4), "striker");
    fresh = nextFresh;
    held = nextHeld;
  }
  EXPECT_EQ(freshChanges, 20);  // before: a swap every cycle
  EXPECT_EQ(heldChanges, 0);    // now: none
  // No preference is exactly the fresh match.
  const auto none = m.rematch(held, RoleHysteresis::none(), item, at(7, 0), 1);
  EXPECT_EQ(roleOf(none, 2), roleOf(m.match(item, at(7, 0), 1), 2));
  // When the robots really exchange sides, the held roles give way.
  const std::string was = roleOf(held, 2);
  const Eigen::Vector2d spot2 = held.of(2)->target, spot3 = held.of(3)->target;
  auto swapped = situationWith({{-14, 0}, spot3, spot2, {1, 0}}, {2, 0});
  const auto after = m.rematch(held, RoleHysteresis{}, item, swapped, 1);
  EXPECT_NE(roleOf(after, 2), was);
  EXPECT_EQ(roleOf(after, 3), was);
}

// The kept cost is max(0, d² * keep-ratio - keep-bonus): a newcomer must be clearly nearer to take a
// single role (the striker, one role among three robots) from its holder.
TEST(RoleMatch, ANewcomerTakesAHeldRoleOnlyWhenClearlyNearer) {
  const Play p = playFrom(kPlay);
  const auto& item = p.states[0].match;
  RoleMatcher m;
  const RoleHysteresis h{0.75, 1.0, 0};
  // Ball at (2, 0): the striker's spot is (1.8, 0). Robot 4 holds it from 3 m away (9 m²).
  const auto start = situationWith({{-14, 0}, {-10, 3}, {-10, -3}, {-1.2, 0}}, {2, 0});
  const auto held = m.match(item, start, 1);
  ASSERT_EQ(roleOf(held, 4), "striker");
  // Robot 2 comes to 2.4 m (5.76 m²) from the spot: kept cost 9 * 0.75 - 1 = 5.75 still wins...
  auto s = situationWith({{-14, 0}, {1.8, 2.4}, {-10, -3}, {-1.2, 0}}, {2, 0});
  EXPECT_EQ(roleOf(m.match(item, s, 1), 2), "striker");  // (the fresh match would give it away)
  EXPECT_EQ(roleOf(m.rematch(held, h, item, s, 1), 4), "striker");
  // ...at 2.39 m (5.71 m²) robot 2 takes it.
  s.teammates[1].position = {1.8, 2.39};
  EXPECT_EQ(roleOf(m.rematch(held, h, item, s, 1), 2), "striker");
}

TEST(RoleMatch, TargetsFollowTheBallAndStayInTheirBox) {
  Target t{Target::Relative::kBallX, {-7, 2}, -11, 2, -10, 10};
  auto s = situationWith({}, {5, 1});
  EXPECT_EQ(resolveTarget(t, s), Eigen::Vector2d(-2, 2));
  s.ball->position = {-8, 0};
  EXPECT_EQ(resolveTarget(t, s), Eigen::Vector2d(-11, 2));  // clamped at min-x
  s.ball.reset();                                           // unknown ball: the centre spot
  EXPECT_EQ(resolveTarget(t, s), Eigen::Vector2d(-7, 2));
}

}  // namespace
}  // namespace roost::strategy
