#include "island_stepper.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace roost::sim {

namespace {

int emptyJob(void*, dcallindex_t, dCallReleaseeID) {
  return 1;  // success: the job's releasee goes on as if it had done its share
}

// True for a helper of an island's parallel stage whose work the island's own thread does alone.
bool isStageHelper(const char* name, dcallindex_t member) {
  if (name == nullptr) return false;
  for (const char* stage :
       {"StepIsland Stage2a", "StepIsland Stage2b", "StepIsland Stage2c", "StepIsland Stage4"})
    if (std::strcmp(name, stage) == 0) return true;
  return member != 0 && std::strcmp(name, "StepIsland Stage0-Bodies") == 0;
}

void postCall(dThreadingImplementationID impl, int* outSummaryFault, dCallReleaseeID* outPostReleasee,
              ddependencycount_t dependenciesCount, dCallReleaseeID dependentReleasee, dCallWaitID callWait,
              dThreadedCallFunction* callFunc, void* callContext, dcallindex_t instanceIndex,
              const char* callName) {
  const dThreadingFunctionsInfo* pool = dThreadingImplementationGetFunctions(impl);
  if (isStageHelper(callName, instanceIndex)) {
    // A helper that has nothing to do: release its share of the dependent job at once, as a helper that
    // finished would, instead of queueing an empty job (a hand-over between threads each).
    if (dependentReleasee != nullptr && outPostReleasee == nullptr && outSummaryFault == nullptr &&
        dependenciesCount == 0 && callWait == nullptr) {
      pool->alter_call_dependencies_count(impl, dependentReleasee, -1);
      return;
    }
    callFunc = &emptyJob;
  }
  pool->post_call(impl, outSummaryFault, outPostReleasee, dependenciesCount, dependentReleasee, callWait,
                  callFunc, callContext, instanceIndex, callName);
}

}  // namespace

IslandStepper::IslandStepper(dWorldID world, unsigned threads, bool adaptive)
    : world_(world), threads_(threads), adaptive_(adaptive) {
  // Every world gets threading implementations of its own: without one ODE falls back to a single
  // process-wide self-threaded implementation whose job list is not locked, and two worlds stepped in two
  // threads at once corrupt it ("ODE INTERNAL ERROR 1: ... ReleaseAJob()").
  single_ = dThreadingAllocateSelfThreadedImplementation();
  singleFunctions_ = *dThreadingImplementationGetFunctions(single_);
  if (threads_ > 1) {
    threading_ = dThreadingAllocateMultiThreadedImplementation();
    pool_ = dThreadingAllocateThreadPool(threads_, 0, dAllocateFlagBasicData, nullptr);
    dThreadingThreadPoolServeMultiThreadedImplementation(pool_, threading_);
    dWorldSetStepIslandsProcessingMaxThreadCount(world_, threads_);
    poolFunctions_ = *dThreadingImplementationGetFunctions(threading_);
    poolFunctions_.post_call = &postCall;
  }
  use(pool_ != nullptr);
}

IslandStepper::~IslandStepper() {
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  if (pool_ != nullptr) {
    dThreadingImplementationShutdownProcessing(threading_);
    dThreadingFreeThreadPool(pool_);
    dThreadingFreeImplementation(threading_);
  }
  dThreadingFreeImplementation(single_);
}

// ODE frees what the world allocated from the old implementation and allocates anew on the next step.
void IslandStepper::use(bool pool) {
  onPool_ = pool;
  if (pool)
    dWorldSetStepThreadingImplementation(world_, &poolFunctions_, threading_);
  else
    dWorldSetStepThreadingImplementation(world_, &singleFunctions_, single_);
}

void IslandStepper::step(double dt) {
  const auto start = std::chrono::steady_clock::now();
  if (dWorldStep(world_, dt) == 0) throw std::runtime_error("simulation: dWorldStep ran out of memory");
  if (pool_ == nullptr || !adaptive_) return;
  windowSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (++windowSteps_ == kWindow) chooseAfterWindow();
}

void IslandStepper::chooseAfterWindow() {
  meanStep_[onPool_ ? 1 : 0] = windowSeconds_ / windowSteps_;
  windowSeconds_ = 0;
  windowSteps_ = 0;
  ++windows_;
  bool next = onPool_;
  if (meanStep_[0] < 0) {
    next = false;
  } else if (meanStep_[1] < 0) {
    next = true;
  } else {
    const bool poolFaster = meanStep_[1] <= meanStep_[0];
    // A clear winner is checked less often: each trial window of the slower one costs its difference.
    const double slower = std::max(meanStep_[0], meanStep_[1]), faster = std::min(meanStep_[0], meanStep_[1]);
    const long probeEvery = slower > kClearGap * faster ? kProbeEveryClear : kProbeEvery;
    next = windows_ % probeEvery == 0 ? !poolFaster : poolFaster;
  }
  if (next != onPool_) use(next);
}

void restoreOrder(dSpaceID space, const std::vector<dGeomID>& geoms) {
  for (dGeomID g : geoms) {
    dSpaceRemove(space, g);
    dSpaceAdd(space, g);
  }
}

}  // namespace roost::sim
