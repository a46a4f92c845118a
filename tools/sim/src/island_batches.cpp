#include "island_batches.hpp"

#include <stdexcept>

#include "ode_runtime.hpp"

namespace roost::sim {

IslandBatches::IslandBatches(IslandStepper& stepper, double dt) : stepper_(stepper), dt_(dt) {
  thread_ = std::thread([this] { run(); });
}

IslandBatches::~IslandBatches() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  for (const auto& island : islands_)  // a step begun and never finished: leave no body disabled
    for (dBodyID b : island)
      dBodyEnable(b);
}

void IslandBatches::begin(std::vector<std::vector<dBodyID>> islands) {
  if (active_) throw std::logic_error("IslandBatches: begin() while a step is active");
  std::lock_guard lock(mutex_);
  islands_ = std::move(islands);
  stepped_.assign(islands_.size(), 0);
  isReleased_.assign(islands_.size(), 0);
  released_.clear();
  steppedCount_ = 0;
  batches_ = 0;
  error_ = nullptr;
  active_ = true;
}

void IslandBatches::release(std::size_t island) {
  {
    std::lock_guard lock(mutex_);
    if (island >= islands_.size() || isReleased_[island]) return;
    isReleased_[island] = 1;
    released_.push_back(island);
  }
  wake_.notify_one();
}

void IslandBatches::finish() {
  if (!active_) return;
  std::unique_lock lock(mutex_);
  for (std::size_t i = 0; i < islands_.size(); ++i) {
    if (isReleased_[i]) continue;
    isReleased_[i] = 1;
    released_.push_back(i);
  }
  wake_.notify_one();
  done_.wait(lock, [this] { return (steppedCount_ == islands_.size() && !busy_) || error_ != nullptr; });
  while (busy_)
    done_.wait(lock);
  active_ = false;
  lastBatches_ = batches_;
  for (const auto& island : islands_)
    for (dBodyID b : island)
      dBodyEnable(b);
  if (error_ != nullptr) std::rethrow_exception(error_);
}

void IslandBatches::run() {
  ensureOde();
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || !released_.empty(); });
    if (stop_) return;
    std::vector<std::size_t> batch;
    batch.swap(released_);
    busy_ = true;
    lock.unlock();
    std::exception_ptr error;
    try {
      stepBatch(batch);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    ++batches_;
    if (error != nullptr) error_ = error;
    for (std::size_t i : batch)
      stepped_[i] = 1;
    steppedCount_ += batch.size();
    done_.notify_all();
  }
}

// Runs on the batch thread; islands_ and stepped_ change only under the lock while no batch runs.
void IslandBatches::stepBatch(const std::vector<std::size_t>& batch) {
  std::vector<char> inBatch(islands_.size(), 0);
  for (std::size_t i : batch)
    inBatch[i] = 1;
  for (std::size_t i = 0; i < islands_.size(); ++i) {
    for (dBodyID b : islands_[i]) {
      if (inBatch[i])
        dBodyEnable(b);
      else
        dBodyDisable(b);
    }
  }
  stepper_.step(dt_);
}

}  // namespace roost::sim
