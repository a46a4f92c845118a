#pragma once
// dWorldStep with ODE's islands stepped on a thread pool, bit for bit the same as stepped in one thread.
//
// Why ODE 0.16's own threaded dWorldStep is not reproducible (step.cpp): every island is also split
// across the pool's threads, stage by stage, each thread taking the next joint from an atomic counter.
// In stage 2c each joint is pushed onto a lock-free list of its bodies' joints in the order the threads
// get to it, and stage 4 sums J' * lambda into each body's constraint force in that list's order, so the
// sum's last bits depend on thread timing. Islands themselves are independent: one island stepped by one
// thread gives the same numbers whichever thread it is.
//
// ODE has no public setting for the threads per island: they are the island threads (util.cpp,
// "stepperAllowedThreadCount = islandsAllowedThreadCount"). So this stepper hands ODE a copy of the pool's
// function table whose post_call turns the helpers of an island's parallel stages into empty jobs:
// "StepIsland Stage2a/2b/2c/4" (the island's own thread runs the same stage itself and so takes every
// joint and body in index order) and every member but the first of "StepIsland Stage0-Bodies" (which the
// island's thread leaves to the group). Each island then runs in one thread, the islands spread over the
// pool. The names are ODE 0.16's (step.cpp); test/sim/island_threads_test.cpp proves the result is the
// same bits as one thread, run after run.
//
// Since both give the same bits, which one runs is only a question of speed, and the answer depends on the
// machine's load: with a free core the pool is faster, on oversubscribed cores its hand-overs between
// threads wait for the scheduler and one thread is faster. So with threads > 1 the stepper times its
// steps and uses the faster: windows of kWindow steps, the first on the pool, the second in the calling
// thread, then the faster one, with one window of the other every kProbeEvery windows (kProbeEveryClear
// when the gap is clear) to follow the load.
//
// The other order that thread timing changes is the collision space's: a geom that moves goes to the
// front of its space's list (dGeomMoved), and the robots' spaces move in the order their islands were
// stepped. restoreOrder() puts the top-level geoms back into one fixed order before each collision pass.

#include <cstddef>
#include <vector>

#include <ode/ode.h>

namespace roost::sim {

class IslandStepper {
 public:
  // threads 1: ODE's self-threaded implementation (everything in the calling thread). adaptive: see above;
  // false steps on the pool always.
  IslandStepper(dWorldID world, unsigned threads, bool adaptive = true);
  ~IslandStepper();
  IslandStepper(const IslandStepper&) = delete;
  IslandStepper& operator=(const IslandStepper&) = delete;

  // One dWorldStep. Throws std::runtime_error if ODE could not get the memory for it.
  void step(double dt);

  unsigned threads() const { return threads_; }
  // Whether the last step ran on the pool (false for threads 1).
  bool onPool() const { return onPool_; }

  static constexpr int kWindow = 25;
  static constexpr int kProbeEvery = 20;
  // When one is more than kClearGap times faster than the other, the trial comes every kProbeEveryClear
  // windows (on an idle machine the pool steps 22 robots in 3.7 ms, one thread in 5.5 ms: a trial every
  // 20 windows cost 0.09 ms a step on average).
  static constexpr double kClearGap = 1.25;
  static constexpr int kProbeEveryClear = 80;

 private:
  void use(bool pool);
  void chooseAfterWindow();

  dWorldID world_;
  unsigned threads_;
  bool adaptive_;
  dThreadingImplementationID single_ = nullptr;  // ODE's self-threaded implementation
  dThreadingImplementationID threading_ = nullptr;
  dThreadingThreadPoolID pool_ = nullptr;
  dThreadingFunctionsInfo singleFunctions_{};
  dThreadingFunctionsInfo poolFunctions_{};
  bool onPool_ = false;
  double windowSeconds_ = 0;
  int windowSteps_ = 0;
  long windows_ = 0;
  double meanStep_[2] = {-1, -1};  // seconds a step in one thread [0] and on the pool [1]; -1 untried
};

// Removes the given geoms from space and adds them back in this order, so that the space's list (and so
// the order of dSpaceCollide's pairs) is the same whatever order they moved in.
void restoreOrder(dSpaceID space, const std::vector<dGeomID>& geoms);

}  // namespace roost::sim
