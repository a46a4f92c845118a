#pragma once
// Runs `count` independent jobs on `workers` processes (fork), one simulation each at a time.
// Processes rather than threads: ODE 0.16's default stepping-threading implementation is shared by all
// worlds of a process, so simulations stepped at the same time in two threads trip its internal
// assertions (see docs/train.md). Each child runs the jobs w, w + workers, ...; its results come back over
// a pipe. With one worker everything runs in the calling process.

#include <cstddef>
#include <functional>
#include <vector>

namespace roost::train {

// job(i) returns exactly `fields` doubles; the result holds job i's at [i * fields, (i + 1) * fields).
// A job that throws (or a child that dies) makes the whole call throw std::runtime_error with its message.
std::vector<double> runJobs(std::size_t count, std::size_t fields, unsigned workers,
                            const std::function<std::vector<double>(std::size_t)>& job);

}  // namespace roost::train
