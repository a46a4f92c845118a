#include "roost/server/phase_times.hpp"

#include <fmt/format.h>
#include <time.h>

namespace roost::server {

namespace {

double seconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

constexpr std::array<const char*, PhaseTimes::kCount> kNames = {"wait",     "parse",  "join",     "step",
                                                                "referee",  "record", "monitors", "prepare",
                                                                "perceive", "write",  "send",     "other"};

}  // namespace

void PhaseTimes::enable() {
  on_ = true;
  current_ = kOther;
  lastCpu_ = startCpu_ = seconds(CLOCK_THREAD_CPUTIME_ID);
  lastWall_ = startWall_ = seconds(CLOCK_MONOTONIC);
  startProcessCpu_ = seconds(CLOCK_PROCESS_CPUTIME_ID);
}

PhaseTimes::Phase PhaseTimes::switchTo(Phase next) {
  const double cpu = seconds(CLOCK_THREAD_CPUTIME_ID);
  const double wall = seconds(CLOCK_MONOTONIC);
  cpu_[current_] += cpu - lastCpu_;
  wall_[current_] += wall - lastWall_;
  lastCpu_ = cpu;
  lastWall_ = wall;
  const Phase left = current_;
  current_ = next;
  return left;
}

std::string PhaseTimes::report(std::uint64_t cycles) const {
  if (!on_ || cycles == 0) return "no phase times";
  const double perCycle = 1000.0 / static_cast<double>(cycles);
  std::string text = "ms a cycle, main thread CPU / wall:";
  for (std::size_t p = 0; p < kCount; ++p)
    text += fmt::format(" {} {:.3f} / {:.3f};", kNames[p], cpu_[p] * perCycle, wall_[p] * perCycle);
  const double threadCpu = seconds(CLOCK_THREAD_CPUTIME_ID) - startCpu_;
  const double processCpu = seconds(CLOCK_PROCESS_CPUTIME_ID) - startProcessCpu_;
  text +=
      fmt::format(" main thread CPU {:.3f}, other threads {:.3f}, wall {:.3f}", threadCpu * perCycle,
                  (processCpu - threadCpu) * perCycle, (seconds(CLOCK_MONOTONIC) - startWall_) * perCycle);
  return text;
}

}  // namespace roost::server
