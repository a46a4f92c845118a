#pragma once
// The CPU time of each agent cycle (one server message in, the reply out), measured on the thread's own
// CPU clock so that waiting for the server and other processes on a loaded machine do not count.

#include <cstdint>
#include <string>
#include <vector>

namespace roost::agent {

class CycleCpu {
 public:
  // The calling thread's CPU time in seconds.
  static double threadSeconds();

  void add(double seconds) { samples_.push_back(seconds); }
  std::size_t count() const { return samples_.size(); }
  // The q-quantile (0-1, nearest rank) in seconds; 0 without samples.
  double quantile(double q) const;
  // "cycle CPU over N cycles: median A us, p99 B us, max C us".
  std::string report() const;

 private:
  std::vector<double> samples_;
};

}  // namespace roost::agent
