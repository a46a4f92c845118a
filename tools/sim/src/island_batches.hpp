#pragma once
// One dWorldStep split into batches of ODE islands, stepped on a thread of its own as their islands become
// ready, with the same bits as one dWorldStep of the whole world (docs/sim.md, "The overlapped step").
//
// Why that holds in ODE 0.16 (util.cpp, BuildIslandsAndEstimateStepperMemoryRequirements; step.cpp):
// - the island search starts an island only from an enabled body, walking the world's body list in order,
//   and takes in every body joined to it (re-enabling it). With every body of the islands not in the batch
//   disabled, exactly the batch's islands are found, each starting from its first body in the world's
//   list, as in a full step, so each is the same list of bodies and joints in the same order;
// - an island's step reads and writes only its own bodies and joints; the force accumulators of the bodies
//   not stepped are left as they are (each island step zeroes only its own), so forces added before the
//   first batch stay until their island's step;
// - auto-disable is off (Simulation never turns it on), so enabling and disabling has no other effect.
// The caller must give whole islands, connected as ODE will connect them in this step (joints, including
// the contact joints of this step's collision pass): a disabled body joined to a stepped one would be
// stepped with it.
//
// Only one thread calls dWorldStep at a time (the batch thread); it may use IslandStepper's pool.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <ode/ode.h>

#include "island_stepper.hpp"

namespace roost::sim {

class IslandBatches {
 public:
  IslandBatches(IslandStepper& stepper, double dt);
  ~IslandBatches();
  IslandBatches(const IslandBatches&) = delete;
  IslandBatches& operator=(const IslandBatches&) = delete;

  // A new step of these islands (every body of the world in exactly one). Not while one is active.
  void begin(std::vector<std::vector<dBodyID>> islands);
  // Island i may be stepped: the batch thread takes it in its next batch (all released islands at once).
  // Between begin() and finish(), the caller touches no body of a released island and no body's enabled
  // flag.
  void release(std::size_t island);
  // Releases what is left, waits until every island has been stepped and enables every body again.
  // Rethrows what a batch threw (dWorldStep out of memory).
  void finish();
  bool active() const { return active_; }
  // dWorldStep calls of the last finished step (1 when every island went in one batch).
  int lastBatches() const { return lastBatches_; }

 private:
  void run();
  void stepBatch(const std::vector<std::size_t>& batch);

  IslandStepper& stepper_;
  double dt_;
  std::vector<std::vector<dBodyID>> islands_;
  std::vector<char> stepped_;
  bool active_ = false;
  int lastBatches_ = 0;

  std::mutex mutex_;
  std::condition_variable wake_;       // the batch thread: released islands or stop
  std::condition_variable done_;       // finish(): a batch is over
  std::vector<std::size_t> released_;  // released, not yet taken by the batch thread
  std::vector<char> isReleased_;
  std::size_t steppedCount_ = 0;
  int batches_ = 0;
  bool busy_ = false;
  bool stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace roost::sim
