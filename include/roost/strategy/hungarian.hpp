#pragma once
// The assignment problem on a rectangular cost matrix (rows: robots, columns: roles), solved exactly by the
// Hungarian (Kuhn-Munkres) method with potentials in O(n^2 m) for n <= m (the smaller side is transposed to
// the rows). Every row gets a distinct column when rows <= columns; otherwise every column gets a distinct
// row and the rows left over get none. The result is a pure function of the matrix: the same costs always
// give the same assignment, which is what lets every agent of the team compute the same one.

#include <cstddef>
#include <vector>

namespace roost::strategy {

// Row-major costs; every entry must be finite.
struct CostMatrix {
  std::size_t rows = 0, cols = 0;
  std::vector<double> cost;

  CostMatrix() = default;
  CostMatrix(std::size_t r, std::size_t c, double fill = 0) : rows(r), cols(c), cost(r * c, fill) {}
  double& operator()(std::size_t r, std::size_t c) { return cost[r * cols + c]; }
  double operator()(std::size_t r, std::size_t c) const { return cost[r * cols + c]; }
};

struct Assignment {
  std::vector<int> columnOfRow;  // -1: the row got no column
  double total = 0;              // sum of the chosen costs
};

// Keeps its work arrays between calls, so solving every cycle does not allocate once warm.
class HungarianSolver {
 public:
  // Throws std::invalid_argument when a cost is NaN or infinite (naming the entry), or the vector does not
  // hold rows * cols entries.
  const Assignment& solve(const CostMatrix& costs);

 private:
  void solveRowsAtMostCols(const CostMatrix& costs, bool transposed);

  Assignment result_;
  std::vector<double> u_, v_, minv_;
  std::vector<int> p_, way_;
  std::vector<char> used_;
};

// One-shot convenience.
Assignment solveAssignment(const CostMatrix& costs);

// The optimum by trying every injective map (for tests, small sizes only: rows and columns <= 8).
Assignment bruteForceAssignment(const CostMatrix& costs);

}  // namespace roost::strategy
