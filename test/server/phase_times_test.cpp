#include "roost/server/phase_times.hpp"

#include <gtest/gtest.h>
#include <time.h>

#include <chrono>
#include <thread>

namespace {

using roost::server::PhaseTimes;

double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

TEST(PhaseTimesTest, OffChargesNothing) {
  PhaseTimes phases;
  phases.enter(PhaseTimes::kStep);
  const double until = threadCpu() + 0.002;
  while (threadCpu() < until) {
  }
  phases.enter(PhaseTimes::kOther);
  EXPECT_FALSE(phases.enabled());
  EXPECT_EQ(phases.cpuSeconds(PhaseTimes::kStep), 0);
  EXPECT_EQ(phases.report(10), "no phase times");
}

TEST(PhaseTimesTest, CpuAndWallGoToThePhaseTheyWereSpentIn) {
  PhaseTimes phases;
  phases.enable();
  EXPECT_EQ(phases.enter(PhaseTimes::kStep), PhaseTimes::kOther);
  const double until = threadCpu() + 0.005;  // 5 ms of this thread's CPU
  while (threadCpu() < until) {
  }
  EXPECT_EQ(phases.enter(PhaseTimes::kWait), PhaseTimes::kStep);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));  // 5 ms of wall, next to no CPU
  phases.enter(PhaseTimes::kOther);

  EXPECT_GE(phases.cpuSeconds(PhaseTimes::kStep), 0.005);
  // Wall is at least the CPU spent, to within the two clocks' reads: the thread's CPU clock and the
  // monotonic one are read one after the other and need not tick at exactly the same rate on a VM, so the
  // 5 ms of wall can come out a little short of the 5 ms of CPU (the exact comparison failed once, in a
  // ctest run beside two matches).
  EXPECT_GE(phases.wallSeconds(PhaseTimes::kStep) + 1e-4, phases.cpuSeconds(PhaseTimes::kStep));
  EXPECT_GE(phases.wallSeconds(PhaseTimes::kWait), 0.005);
  EXPECT_LT(phases.cpuSeconds(PhaseTimes::kWait), phases.cpuSeconds(PhaseTimes::kStep));
  EXPECT_EQ(phases.cpuSeconds(PhaseTimes::kSend), 0);
  const std::string report = phases.report(1);
  for (const char* name : {"wait ", "parse ", "step ", "send ", "other ", "other threads "})
    EXPECT_NE(report.find(name), std::string::npos) << name << " in " << report;
}

}  // namespace
