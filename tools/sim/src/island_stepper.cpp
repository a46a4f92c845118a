#include "island_stepper.hpp"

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
  if (isStageHelper(callName, instanceIndex)) callFunc = &emptyJob;
  dThreadingImplementationGetFunctions(impl)->post_call(impl, outSummaryFault, outPostReleasee,
                                                        dependenciesCount, dependentReleasee, callWait,
                                                        callFunc, callContext, instanceIndex, callName);
}

}  // namespace

IslandStepper::IslandStepper(dWorldID world, unsigned threads) : world_(world), threads_(threads) {
  // Every world gets a threading implementation of its own: without one ODE falls back to a single
  // process-wide self-threaded implementation whose job list is not locked, and two worlds stepped in two
  // threads at once corrupt it ("ODE INTERNAL ERROR 1: ... ReleaseAJob()").
  if (threads_ > 1) {
    threading_ = dThreadingAllocateMultiThreadedImplementation();
    pool_ = dThreadingAllocateThreadPool(threads_, 0, dAllocateFlagBasicData, nullptr);
    dThreadingThreadPoolServeMultiThreadedImplementation(pool_, threading_);
    dWorldSetStepIslandsProcessingMaxThreadCount(world_, threads_);
    functions_ = *dThreadingImplementationGetFunctions(threading_);
    functions_.post_call = &postCall;
  } else {
    threading_ = dThreadingAllocateSelfThreadedImplementation();
    functions_ = *dThreadingImplementationGetFunctions(threading_);
  }
  dWorldSetStepThreadingImplementation(world_, &functions_, threading_);
}

IslandStepper::~IslandStepper() {
  if (pool_ != nullptr) {
    dThreadingImplementationShutdownProcessing(threading_);
    dThreadingFreeThreadPool(pool_);
  }
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dThreadingFreeImplementation(threading_);
}

void IslandStepper::step(double dt) {
  if (dWorldStep(world_, dt) == 0) throw std::runtime_error("simulation: dWorldStep ran out of memory");
}

void restoreOrder(dSpaceID space, const std::vector<dGeomID>& geoms) {
  for (dGeomID g : geoms) {
    dSpaceRemove(space, g);
    dSpaceAdd(space, g);
  }
}

}  // namespace roost::sim
