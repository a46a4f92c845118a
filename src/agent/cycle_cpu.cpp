#include "roost/agent/cycle_cpu.hpp"

#include <time.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace roost::agent {

double CycleCpu::threadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double CycleCpu::quantile(double q) const {
  if (samples_.empty()) return 0;
  std::vector<double> sorted = samples_;
  const double clamped = std::clamp(std::isfinite(q) ? q : 1.0, 0.0, 1.0);
  const auto rank = static_cast<std::size_t>(std::ceil(clamped * static_cast<double>(sorted.size())));
  const std::size_t index = rank == 0 ? 0 : rank - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(index), sorted.end());
  return sorted[index];
}

std::string CycleCpu::report() const {
  return fmt::format("cycle CPU over {} cycles: median {:.0f} us, p99 {:.0f} us, max {:.0f} us", count(),
                     quantile(0.5) * 1e6, quantile(0.99) * 1e6, quantile(1.0) * 1e6);
}

}  // namespace roost::agent
