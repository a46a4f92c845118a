// The rules of the behavior model, each on a small toy tree.
#include <gtest/gtest.h>

#include "fixture.hpp"

namespace roost::behavior::toy {
namespace {

using EngineTest = TreeTest;

TEST_F(EngineTest, StepsRunInOrderAndAdvanceWhenTheirSlotsAreDone) {
  load(R"(<behavior name="root"><step><slot><leaf type="probe" label="one"/></slot></step>
          <step><slot><leaf type="probe" label="two"/></slot></step></behavior>)");
  EXPECT_EQ(tick(), Status::Running);
  EXPECT_EQ(ran(), "one");
  EXPECT_EQ(tick(), Status::Running);
  EXPECT_EQ(ran(), "one");
  world.status["one"] = Status::Success;
  EXPECT_EQ(tick(), Status::Running);
  EXPECT_EQ(ran(), "one two");  // step 1 achieved: step 2 starts in the same cycle
  EXPECT_EQ(tick(), Status::Running);
  EXPECT_EQ(ran(), "two");
  world.status["two"] = Status::Success;
  EXPECT_EQ(tick(), Status::Success);
}

TEST_F(EngineTest, StepWithAGoalAdvancesWhenTheGoalIsAchieved) {
  load(R"(<behavior name="root">
            <step><slot goal="at_target"><arg name="x" value="0.5"/><leaf type="walk" speed="1"/></slot></step>
            <step><slot><leaf type="probe" label="after"/></slot></step></behavior>)");
  int ticks = 0;
  while (ran() != "after" && ticks < 200) {
    tick();
    ++ticks;
  }
  EXPECT_NEAR(world.x, 0.5, 0.05);
  EXPECT_GE(ticks, 24);  // 0.5 m at 1 m/s and 20 ms per tick
  EXPECT_LE(ticks, 27);
}

TEST_F(EngineTest, SlotsOfAStepRunInParallelAndTheStepWaitsForAll) {
  load(R"(<behavior name="root"><step>
            <slot><leaf type="probe" label="left"/></slot>
            <slot><leaf type="probe" label="right"/></slot></step>
          <step><slot><leaf type="probe" label="next"/></slot></step></behavior>)");
  tick();
  EXPECT_EQ(ran(), "left right");
  world.status["left"] = Status::Success;
  tick();
  EXPECT_EQ(ran(), "left right");
  tick();
  EXPECT_EQ(ran(), "right");  // left's slot is done, it is not run again
  world.status["right"] = Status::Success;
  tick();
  EXPECT_EQ(ran(), "right next");
}

constexpr const char* kTwoCandidates = R"(<behavior name="root"><step><slot>
    <leaf name="a" type="probe" label="a"/><leaf name="b" type="probe" label="b"/></slot></step></behavior>)";

TEST_F(EngineTest, TheMostCapableCandidateRuns) {
  load(kTwoCandidates);
  world.capability = {{"a", 0.3}, {"b", 0.7}};
  tick();
  EXPECT_EQ(ran(), "b");
  world.capability = {{"a", 0.8}, {"b", 0.7}};
  tick();
  EXPECT_EQ(ran(), "a");
  EXPECT_NE(trace.changes().find("switched from b (0.70) to a (0.80)"), std::string::npos) << trace.changes();
}

TEST_F(EngineTest, TiesKeepTheCurrentChoiceAndFirstChoiceGoesToDocumentOrder) {
  load(kTwoCandidates);
  world.capability = {{"a", 0.5}, {"b", 0.5}};
  tick();
  EXPECT_EQ(ran(), "a");  // a fresh tie: the first listed
  world.capability = {{"a", 0.2}, {"b", 0.5}};
  tick();
  EXPECT_EQ(ran(), "b");
  world.capability = {{"a", 0.5}, {"b", 0.5}};
  for (int i = 0; i < 5; ++i) {
    tick();
    EXPECT_EQ(ran(), "b");  // a catches up: the tie keeps b, no flicker
  }
}

TEST_F(EngineTest, ConfidenceBreaksATieBetweenNewCandidates) {
  load(kTwoCandidates);
  world.capability = {{"a", 0.5}, {"b", 0.5}};
  world.confidence = {{"a", 0.4}, {"b", 0.9}};
  tick();
  EXPECT_EQ(ran(), "b");
}

TEST_F(EngineTest, HysteresisKeepsTheCurrentChoiceUntilAChallengerIsClearlyBetter) {
  load(R"(<behavior name="root"><step><slot hysteresis="0.2">
    <leaf name="a" type="probe" label="a"/><leaf name="b" type="probe" label="b"/></slot></step></behavior>)");
  world.capability = {{"a", 0.3}, {"b", 0.5}};
  tick();
  EXPECT_EQ(ran(), "b");
  world.capability = {{"a", 0.65}, {"b", 0.5}};
  tick();
  EXPECT_EQ(ran(), "b");
  world.capability = {{"a", 0.75}, {"b", 0.5}};
  tick();
  EXPECT_EQ(ran(), "a");
}

TEST_F(EngineTest, NoCapableCandidateFailsTheBehavior) {
  load(kTwoCandidates);
  world.capability = {{"a", 0.0}, {"b", 0.0}};
  EXPECT_EQ(tick(), Status::Failure);
  EXPECT_EQ(ran(), "");
}

TEST_F(EngineTest, CapabilityIsClampedAndNanCountsAsZero) {
  load(kTwoCandidates);
  world.capability = {{"a", std::nan("")}, {"b", 7.0}};
  tick();
  EXPECT_EQ(ran(), "b");
  EXPECT_NE(trace.compact().find("b[R]=1.00"), std::string::npos) << trace.compact();
  EXPECT_NE(trace.compact().find("a=0.00"), std::string::npos) << trace.compact();
}

TEST_F(EngineTest, ACommittedBehaviorKeepsRunningUntilItsGoalIsAchieved) {
  load(R"(<behavior name="root"><step><slot>
    <leaf name="a" type="probe" label="a" commit="true"/><leaf name="b" type="probe" label="b"/></slot></step>
    </behavior>)");
  world.capability = {{"a", 0.6}, {"b", 0.4}};
  tick();
  EXPECT_EQ(ran(), "a");
  EXPECT_TRUE(tree->isCommitted("a"));
  world.capability = {{"a", 0.1}, {"b", 0.9}};
  tick();
  EXPECT_EQ(ran(), "a");  // committed: b may be better, a keeps running
  EXPECT_NE(trace.changes().find("kept committed a"), std::string::npos) << trace.changes();
  world.status["a"] = Status::Success;
  tick();
  EXPECT_EQ(ran(), "a");  // finishes its run
  EXPECT_FALSE(tree->isCommitted("a"));
  world.status.erase("a");
  tick();
  EXPECT_EQ(ran(), "b");
}

TEST_F(EngineTest, CommitmentEndsWhenTheGoalIsNoLongerAchievable) {
  load(R"(<behavior name="root"><step><slot>
    <leaf name="a" type="probe" label="a" commit="true"/><leaf name="b" type="probe" label="b"/></slot></step>
    </behavior>)");
  world.capability = {{"a", 0.6}, {"b", 0.4}};
  tick();
  world.capability = {{"a", 0.0}, {"b", 0.4}};
  tick();
  EXPECT_EQ(ran(), "b");
  EXPECT_NE(trace.changes().find("committed a no longer achievable"), std::string::npos) << trace.changes();
}

TEST_F(EngineTest, ACommittedBehaviorStopsWhenItsOwnGoalIsAchieved) {
  load(R"(<leaf name="a" type="probe" label="a" commit="true" goal="flag_a"/>)");
  EXPECT_EQ(tick(), Status::Running);
  EXPECT_TRUE(tree->isCommitted("a"));
  world.flags["a"] = true;
  EXPECT_EQ(tick(), Status::Success);
  EXPECT_EQ(ran(), "");
  EXPECT_FALSE(tree->isCommitted("a"));
}

constexpr const char* kSicc = R"(
  <behavior name="root"><step><slot>
    <use ref="attack"/><leaf name="defend" type="probe" label="defend"/></slot></step></behavior>
  <behavior name="attack" sicc="%s"><step><slot>
    <leaf name="kick" type="probe" label="kick" commit="true"/></slot></step></behavior>)";

std::string withSicc(bool sicc) {
  std::string xml = kSicc;
  xml.replace(xml.find("%s"), 2, sicc ? "true" : "false");
  return xml;
}

TEST_F(EngineTest, SiccMakesTheParentCommitWhileAChildIsCommitted) {
  load(withSicc(true));
  world.capability = {{"kick", 0.8}, {"defend", 0.5}};
  tick();
  EXPECT_EQ(ran(), "kick");
  EXPECT_TRUE(tree->isCommitted("kick"));
  EXPECT_TRUE(tree->isCommitted("attack"));
  world.capability = {{"kick", 0.2}, {"defend", 0.9}};
  tick();
  EXPECT_EQ(ran(), "kick");  // the root cannot cancel attack while kick is committed
  world.status["kick"] = Status::Success;
  tick();
  world.status.erase("kick");
  tick();
  EXPECT_EQ(ran(), "defend");
}

TEST_F(EngineTest, WithoutSiccAHigherLevelCancelsTheCommittedChild) {
  load(withSicc(false));
  world.capability = {{"kick", 0.8}, {"defend", 0.5}};
  tick();
  EXPECT_FALSE(tree->isCommitted("attack"));
  world.capability = {{"kick", 0.2}, {"defend", 0.9}};
  tick();
  EXPECT_EQ(ran(), "defend");
}

TEST_F(EngineTest, ACompositeIsAsCapableAsItsWeakestSlot) {
  load(R"(<behavior name="root"><step><slot><use ref="pair"/><leaf name="solo" type="probe" label="solo"/>
    </slot></step></behavior>
    <behavior name="pair"><step><slot><leaf type="probe" label="x"/></slot>
    <slot><leaf type="probe" label="y"/><leaf type="probe" label="z"/></slot></step></behavior>)");
  world.capability = {{"x", 0.9}, {"y", 0.3}, {"z", 0.6}, {"solo", 0.55}};
  tick();
  EXPECT_EQ(ran(), "x z");  // pair = min(0.9, max(0.3, 0.6)) = 0.6 > 0.55
  world.capability["z"] = 0.5;
  tick();
  EXPECT_EQ(ran(), "solo");
}

TEST_F(EngineTest, ASharedBehaviorRunsOncePerTickUnderTwoActiveParents) {
  load(R"(<behavior name="root"><step>
      <slot><use ref="left"/></slot><slot><use ref="right"/></slot></step></behavior>
    <behavior name="left"><step><slot><use ref="look"/></slot></step></behavior>
    <behavior name="right"><step><slot><use ref="look"/></slot></step></behavior>
    <leaf name="look" type="probe" label="look"/>)");
  tick();
  EXPECT_EQ(ran(), "look");
  EXPECT_NE(trace.tree().find("already ran this tick"), std::string::npos) << trace.tree();
  const std::string d = tree->describe();
  EXPECT_NE(d.find("look (shared, defined above)"), std::string::npos) << d;
  EXPECT_EQ(tree->activeNames(), (std::vector<std::string>{"root", "left", "look", "right"}));
}

TEST_F(EngineTest, APreconditionMakesACandidateIncapable) {
  load(R"(<behavior name="root"><step><slot>
    <leaf name="a" type="probe" label="a" when="flag_a"/><use ref="b" when="not flag_a"/></slot></step></behavior>
    <leaf name="b" type="probe" label="b"/>)");
  world.capability = {{"a", 0.9}, {"b", 0.1}};
  tick();
  EXPECT_EQ(ran(), "b");
  world.flags["a"] = true;
  tick();
  EXPECT_EQ(ran(), "a");
}

TEST_F(EngineTest, ExpressionsCombineWithAndOrNot) {
  load(R"xml(<priority name="root">
      <leaf type="probe" label="hit" when="(flag_a and not flag_b) || (flag_c &amp;&amp; !flag_d)"/>
      <leaf type="probe" label="miss"/></priority>)xml");
  auto run = [&](bool a, bool b, bool c, bool d) {
    world.flags = {{"a", a}, {"b", b}, {"c", c}, {"d", d}};
    tick();
    return ran();
  };
  EXPECT_EQ(run(true, false, false, false), "hit");
  EXPECT_EQ(run(true, true, false, false), "miss");
  EXPECT_EQ(run(false, false, true, false), "hit");
  EXPECT_EQ(run(false, false, true, true), "miss");
  EXPECT_EQ(run(false, false, false, false), "miss");
}

TEST_F(EngineTest, SequenceRunsChildrenInOrderEachGatedByItsPrecondition) {
  load(R"(<sequence name="root">
      <leaf type="count" n="2" label="first"/>
      <leaf type="count" n="1" label="second" when="flag_a"/>
      <leaf type="count" n="1" label="third"/></sequence>)");
  EXPECT_EQ(tick(), Status::Running);
  EXPECT_EQ(ran(), "first");
  EXPECT_EQ(tick(), Status::Running);
  EXPECT_EQ(ran(), "first");  // done; second waits for flag_a
  EXPECT_EQ(tick(), Status::Running);
  EXPECT_EQ(ran(), "");
  EXPECT_NE(trace.changes().find("waiting for the precondition of root/count#2"), std::string::npos)
      << trace.changes();
  world.flags["a"] = true;
  EXPECT_EQ(tick(), Status::Success);
  EXPECT_EQ(ran(), "second third");
}

TEST_F(EngineTest, SequenceCanSkipOrFailOnAFalsePrecondition) {
  load(R"(<sequence name="skipping" on-false="skip">
      <leaf type="count" n="1" label="one"/><leaf type="count" n="1" label="two" when="flag_a"/>
      <leaf type="count" n="1" label="three"/></sequence>
    <sequence name="failing" on-false="fail">
      <leaf type="count" n="1" label="one"/><leaf type="count" n="1" label="two" when="flag_a"/></sequence>)",
       "skipping");
  EXPECT_EQ(tick(), Status::Success);
  EXPECT_EQ(ran(), "one three");
  load(R"(<sequence name="failing" on-false="fail">
      <leaf type="count" n="1" label="one"/><leaf type="count" n="1" label="two" when="flag_a"/></sequence>)");
  EXPECT_EQ(tick(), Status::Failure);
  EXPECT_EQ(ran(), "one");
}

TEST_F(EngineTest, SequenceFailsWhenAChildFails) {
  load(R"(<sequence name="root"><leaf type="probe" label="p"/><leaf type="probe" label="q"/></sequence>)");
  world.status["p"] = Status::Failure;
  EXPECT_EQ(tick(), Status::Failure);
  EXPECT_EQ(ran(), "p");
}

TEST_F(EngineTest, LoopRepeatsItsChildACountOfTimes) {
  load(R"(<loop name="root" count="3"><leaf type="count" n="2" label="c"/></loop>)");
  int ticks = 0;
  Status s = Status::Running;
  while (s == Status::Running && ticks < 20) {
    s = tick();
    ++ticks;
  }
  EXPECT_EQ(s, Status::Success);
  EXPECT_EQ(ticks, 6);
  EXPECT_EQ(world.entered.size(), 0u);  // count leaves are not probes; nothing else entered
}

TEST_F(EngineTest, LoopRunsWhileItsPreconditionHolds) {
  load(R"(<loop name="root" while="flag_a"><leaf type="probe" label="p"/></loop>)");
  world.flags["a"] = true;
  world.status["p"] = Status::Success;
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(tick(), Status::Running);
  EXPECT_EQ(world.entered["p"], 4);  // a new iteration each tick
  world.flags["a"] = false;
  EXPECT_EQ(tick(), Status::Success);
  EXPECT_EQ(ran(), "");
}

TEST_F(EngineTest, LoopStopsAfterItsDuration) {
  load(R"(<loop name="root" duration="0.1"><leaf type="probe" label="p"/></loop>)");
  int ticks = 0;
  while (tick() == Status::Running && ticks < 100)
    ++ticks;
  EXPECT_EQ(ticks, 5);  // t = 0, 0.02 ... 0.08 run; at 0.1 the time is up
}

TEST_F(EngineTest, LoopFailsWhenItsChildFails) {
  load(R"(<loop name="root" count="5"><leaf type="probe" label="p"/></loop>)");
  world.status["p"] = Status::Failure;
  EXPECT_EQ(tick(), Status::Failure);
}

constexpr const char* kPriority = R"(<priority name="root" preempt="%s">
    <leaf name="urgent" type="probe" label="urgent" when="flag_a"/>
    <leaf name="normal" type="probe" label="normal" when="flag_b" commit="%c"/>
    <leaf name="idle" type="probe" label="idle"/></priority>)";

std::string priority(const char* preempt, bool commit) {
  std::string xml = kPriority;
  xml.replace(xml.find("%s"), 2, preempt);
  xml.replace(xml.find("%c"), 2, commit ? "true" : "false");
  return xml;
}

TEST_F(EngineTest, PrioritySelectorRunsTheFirstChildWhosePreconditionHolds) {
  load(priority("uncommitted", false));
  tick();
  EXPECT_EQ(ran(), "idle");
  world.flags["b"] = true;
  tick();
  EXPECT_EQ(ran(), "normal");
  EXPECT_NE(trace.changes().find("normal preempted idle"), std::string::npos) << trace.changes();
  world.flags["a"] = true;
  tick();
  EXPECT_EQ(ran(), "urgent");  // preempts as soon as its precondition holds
  world.flags["a"] = false;
  tick();
  EXPECT_EQ(ran(), "normal");
  world.flags["b"] = false;
  tick();
  EXPECT_EQ(ran(), "idle");
}

TEST_F(EngineTest, PriorityDoesNotPreemptACommittedChildUnlessToldTo) {
  load(priority("uncommitted", true));
  world.flags["b"] = true;
  tick();
  EXPECT_EQ(ran(), "normal");
  world.flags = {{"a", true}, {"b", false}};
  tick();
  EXPECT_EQ(ran(), "normal");  // committed: neither urgent nor its own false precondition stop it
  world.status["normal"] = Status::Success;
  tick();
  tick();
  EXPECT_EQ(ran(), "urgent");

  load(priority("always", true));
  world.flags = {{"b", true}};
  world.status.clear();
  tick();
  EXPECT_EQ(ran(), "normal");
  world.flags["a"] = true;
  tick();
  EXPECT_EQ(ran(), "urgent");
}

TEST_F(EngineTest, PriorityFailsWhenNoPreconditionHolds) {
  load(R"(<priority name="root"><leaf type="probe" label="p" when="flag_a"/></priority>)");
  EXPECT_EQ(tick(), Status::Failure);
}

TEST_F(EngineTest, ALeafIsEnteredAgainAfterItStoppedRunning) {
  load(kTwoCandidates);
  world.capability = {{"a", 0.6}, {"b", 0.4}};
  tick();
  tick();
  EXPECT_EQ(world.entered["a"], 1);
  world.capability = {{"a", 0.1}, {"b", 0.4}};
  tick();
  world.capability = {{"a", 0.6}, {"b", 0.4}};
  tick();
  EXPECT_EQ(world.entered["a"], 2);
  EXPECT_EQ(world.entered["b"], 1);
}

TEST_F(EngineTest, CapabilityOfALeafDependsOnTheGoalItIsGiven) {
  load(R"(<behavior name="root"><step><slot goal="at_target"><arg name="x" value="2"/>
      <leaf name="fast" type="walk" speed="2"/><leaf name="slow" type="walk" speed="0.5"/></slot></step>
    </behavior>)");
  tick();
  EXPECT_NE(trace.compact().find("fast[R]=0.50~0.90"), std::string::npos) << trace.compact();
  EXPECT_NE(trace.compact().find("slow=0.20~0.90"), std::string::npos) << trace.compact();
}

TEST_F(EngineTest, GenericWaitLeafUsesTheTickTime) {
  load(
      R"(<sequence name="root"><leaf type="wait" duration="0.05"/><leaf type="probe" label="after"/></sequence>)");
  int ticks = 0;
  while (ran() != "after" && ticks < 50) {
    tick();
    ++ticks;
  }
  EXPECT_EQ(ticks, 4);  // 0, 0.02, 0.04 wait; at 0.06 wait succeeds and "after" runs
}

}  // namespace
}  // namespace roost::behavior::toy
