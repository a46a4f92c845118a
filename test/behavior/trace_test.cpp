// The trace of a tick: active path, every candidate's capability, commitment and why a choice changed, in
// the compact log form and the indented tree form.
#include <gtest/gtest.h>

#include "fixture.hpp"

namespace roost::behavior::toy {
namespace {

using TraceTest = TreeTest;

constexpr const char* kTree = R"(
  <behavior name="root"><step><slot goal="at_target"><arg name="x" value="1"/>
    <use ref="attack"/><leaf name="defend" type="probe" label="defend" confidence="0.5"/></slot></step></behavior>
  <behavior name="attack" sicc="true"><step><slot>
    <leaf name="kick" type="probe" label="kick" commit="true"/></slot></step></behavior>)";

TEST_F(TraceTest, CompactAndTreeFormsOfTheFirstTick) {
  load(kTree);
  world.capability = {{"kick", 0.8}, {"defend", 0.5}};
  tick();
  EXPECT_EQ(trace.tick, 1u);
  EXPECT_EQ(
      trace.compact(),
      "#1 t=0.000 root[R]{slot(at_target)[R] \"chose attack (0.80)\"{attack[R C]=0.80{slot[R] \"chose kick "
      "(0.80)\"{kick[R C]=0.80}} defend=0.50~0.50}}");
  EXPECT_EQ(trace.tree(),
            "root  behavior  running\n"
            "  slot(at_target)  running  -- chose attack (0.80)\n"
            "    * attack  behavior  running  capability 0.80  COMMITTED\n"
            "      slot  running  -- chose kick (0.80)\n"
            "        * kick  leaf probe  running  capability 0.80  COMMITTED\n"
            "      defend  leaf probe  capability 0.50 confidence 0.50\n");
}

TEST_F(TraceTest, ChangesSayWhyAChoiceChangedOrWasKept) {
  load(kTree);
  world.capability = {{"kick", 0.8}, {"defend", 0.5}};
  tick();
  tick();
  EXPECT_EQ(trace.changes(), "");  // nothing changed
  world.capability = {{"kick", 0.2}, {"defend", 0.9}};
  tick();
  EXPECT_EQ(trace.changes(), "slot(at_target): kept committed attack (0.20) over defend (0.90)");
  world.status["kick"] = Status::Success;
  tick();
  EXPECT_EQ(trace.changes(),
            "slot(at_target): kept committed attack (0.20) over defend (0.90); attack: last step achieved");
  world.status.clear();
  tick();
  EXPECT_EQ(trace.changes(), "slot(at_target): switched from attack (0.20) to defend (0.90)");
  EXPECT_EQ(tree->activeNames(), (std::vector<std::string>{"root", "defend"}));
}

TEST_F(TraceTest, GoalAchievedShowsAsSuccessWithNothingRunning) {
  load(kTree);
  world.x = 1.0;
  tick();
  EXPECT_EQ(trace.compact(), "#1 t=0.000 root[S] \"last step achieved\"{slot(at_target)[S]}");
  EXPECT_EQ(ran(), "");
}

TEST_F(TraceTest, AnUntracedTickLeavesTheTraceAlone) {
  load(kTree);
  tick();
  const std::string before = trace.compact();
  tree->tick(context, now, nullptr);
  EXPECT_EQ(trace.compact(), before);
  EXPECT_EQ(tree->ticks(), 2u);
}

}  // namespace
}  // namespace roost::behavior::toy
