#include "roost/strategy/hungarian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace roost::strategy {
namespace {

void check(const CostMatrix& costs) {
  if (costs.cost.size() != costs.rows * costs.cols) {
    throw std::invalid_argument("cost matrix: " + std::to_string(costs.cost.size()) + " entries for " +
                                std::to_string(costs.rows) + " x " + std::to_string(costs.cols));
  }
  for (std::size_t i = 0; i < costs.cost.size(); ++i) {
    if (!std::isfinite(costs.cost[i])) {
      throw std::invalid_argument("cost matrix: entry (" + std::to_string(i / costs.cols) + ", " +
                                  std::to_string(i % costs.cols) + ") is not finite");
    }
  }
}

}  // namespace

const Assignment& HungarianSolver::solve(const CostMatrix& costs) {
  check(costs);
  result_.columnOfRow.assign(costs.rows, -1);
  result_.total = 0;
  if (costs.rows == 0 || costs.cols == 0) return result_;
  solveRowsAtMostCols(costs, costs.rows > costs.cols);
  return result_;
}

// The shortest-augmenting-path form with row and column potentials u, v (1-based, column 0 is the virtual
// start): each of the n rows is added in turn and the matching grows along a path of zero reduced cost.
void HungarianSolver::solveRowsAtMostCols(const CostMatrix& costs, bool transposed) {
  const std::size_t n = transposed ? costs.cols : costs.rows;
  const std::size_t m = transposed ? costs.rows : costs.cols;
  auto a = [&](std::size_t i, std::size_t j) {
    return transposed ? costs(j - 1, i - 1) : costs(i - 1, j - 1);
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  u_.assign(n + 1, 0);
  v_.assign(m + 1, 0);
  p_.assign(m + 1, 0);
  way_.assign(m + 1, 0);
  minv_.resize(m + 1);
  used_.resize(m + 1);
  for (std::size_t i = 1; i <= n; ++i) {
    p_[0] = static_cast<int>(i);
    std::size_t j0 = 0;
    std::fill(minv_.begin(), minv_.end(), kInf);
    std::fill(used_.begin(), used_.end(), 0);
    do {
      used_[j0] = 1;
      const auto i0 = static_cast<std::size_t>(p_[j0]);
      double delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used_[j]) continue;
        const double cur = a(i0, j) - u_[i0] - v_[j];
        if (cur < minv_[j]) {
          minv_[j] = cur;
          way_[j] = static_cast<int>(j0);
        }
        if (minv_[j] < delta) {
          delta = minv_[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used_[j]) {
          u_[static_cast<std::size_t>(p_[j])] += delta;
          v_[j] -= delta;
        } else {
          minv_[j] -= delta;
        }
      }
      j0 = j1;
    } while (p_[j0] != 0);
    do {
      const auto j1 = static_cast<std::size_t>(way_[j0]);
      p_[j0] = p_[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (std::size_t j = 1; j <= m; ++j) {
    if (p_[j] == 0) continue;
    const std::size_t i = static_cast<std::size_t>(p_[j]);
    const std::size_t row = transposed ? j - 1 : i - 1;
    const std::size_t col = transposed ? i - 1 : j - 1;
    result_.columnOfRow[row] = static_cast<int>(col);
    result_.total += costs(row, col);
  }
}

Assignment solveAssignment(const CostMatrix& costs) {
  HungarianSolver solver;
  return solver.solve(costs);
}

Assignment bruteForceAssignment(const CostMatrix& costs) {
  check(costs);
  if (costs.rows > 8 || costs.cols > 8) throw std::invalid_argument("brute force: at most 8 x 8");
  Assignment best;
  best.columnOfRow.assign(costs.rows, -1);
  best.total = std::numeric_limits<double>::infinity();
  if (costs.rows == 0 || costs.cols == 0) {
    best.total = 0;
    return best;
  }
  // Every permutation of the larger side, the first min(rows, cols) of it paired with the smaller side.
  const std::size_t k = std::min(costs.rows, costs.cols);
  std::vector<int> perm(std::max(costs.rows, costs.cols));
  std::iota(perm.begin(), perm.end(), 0);
  do {
    double total = 0;
    for (std::size_t s = 0; s < k; ++s) {
      total += costs.rows <= costs.cols ? costs(s, static_cast<std::size_t>(perm[s]))
                                        : costs(static_cast<std::size_t>(perm[s]), s);
    }
    if (total < best.total) {
      best.total = total;
      std::fill(best.columnOfRow.begin(), best.columnOfRow.end(), -1);
      for (std::size_t s = 0; s < k; ++s) {
        if (costs.rows <= costs.cols)
          best.columnOfRow[s] = perm[s];
        else
          best.columnOfRow[static_cast<std::size_t>(perm[s])] = static_cast<int>(s);
      }
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace roost::strategy
