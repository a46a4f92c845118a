#include "roost/strategy/hungarian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

namespace roost::strategy {
namespace {

double totalOf(const CostMatrix& c, const Assignment& a) {
  double t = 0;
  for (std::size_t r = 0; r < a.columnOfRow.size(); ++r) {
    if (a.columnOfRow[r] >= 0) t += c(r, static_cast<std::size_t>(a.columnOfRow[r]));
  }
  return t;
}

void expectValid(const CostMatrix& c, const Assignment& a) {
  ASSERT_EQ(a.columnOfRow.size(), c.rows);
  std::set<int> used;
  std::size_t assigned = 0;
  for (int col : a.columnOfRow) {
    if (col < 0) continue;
    EXPECT_LT(col, static_cast<int>(c.cols));
    EXPECT_TRUE(used.insert(col).second) << "column " << col << " used twice";
    ++assigned;
  }
  EXPECT_EQ(assigned, std::min(c.rows, c.cols));
  EXPECT_NEAR(a.total, totalOf(c, a), 1e-9);
}

TEST(Hungarian, KnownThreeByThree) {
  CostMatrix c(3, 3);
  c.cost = {4, 1, 3, 2, 0, 5, 3, 2, 2};
  const auto a = solveAssignment(c);
  expectValid(c, a);
  EXPECT_DOUBLE_EQ(a.total, 5);  // 1 + 2 + 2
  EXPECT_EQ(a.columnOfRow, (std::vector<int>{1, 0, 2}));
}

TEST(Hungarian, EqualsBruteForceOnRandomMatrices) {
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<int> size(1, 7);
  std::uniform_real_distribution<double> value(-5, 50);
  std::uniform_int_distribution<int> small(0, 3);  // many ties
  HungarianSolver solver;
  for (int trial = 0; trial < 600; ++trial) {
    CostMatrix c(static_cast<std::size_t>(size(rng)), static_cast<std::size_t>(size(rng)));
    for (double& x : c.cost)
      x = trial % 3 == 0 ? small(rng) : value(rng);
    const Assignment& a = solver.solve(c);
    const Assignment b = bruteForceAssignment(c);
    SCOPED_TRACE("trial " + std::to_string(trial) + ": " + std::to_string(c.rows) + " x " +
                 std::to_string(c.cols));
    expectValid(c, a);
    EXPECT_NEAR(a.total, b.total, 1e-9);
  }
}

TEST(Hungarian, MoreRobotsThanRolesLeavesTheCostliestOut) {
  CostMatrix c(3, 1);
  c.cost = {5, 1, 9};
  const auto a = solveAssignment(c);
  EXPECT_EQ(a.columnOfRow, (std::vector<int>{-1, 0, -1}));
  EXPECT_DOUBLE_EQ(a.total, 1);
}

TEST(Hungarian, SameMatrixSameAnswerEvenWithTies) {
  CostMatrix c(4, 4, 1.0);  // every assignment is optimal
  const auto a = solveAssignment(c);
  HungarianSolver warm;
  warm.solve(CostMatrix(2, 5, 3.0));
  const auto b = warm.solve(c);
  EXPECT_EQ(a.columnOfRow, b.columnOfRow);
}

TEST(Hungarian, EmptyMatrix) {
  EXPECT_TRUE(solveAssignment(CostMatrix(0, 3)).columnOfRow.empty());
  EXPECT_EQ(solveAssignment(CostMatrix(2, 0)).columnOfRow, (std::vector<int>{-1, -1}));
}

TEST(Hungarian, RejectsNonFiniteCostsNamingTheEntry) {
  CostMatrix c(2, 2, 1.0);
  c(1, 0) = std::numeric_limits<double>::quiet_NaN();
  try {
    solveAssignment(c);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("(1, 0)"), std::string::npos) << e.what();
  }
  c(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(solveAssignment(c), std::invalid_argument);
  CostMatrix bad(2, 2);
  bad.cost.pop_back();
  EXPECT_THROW(solveAssignment(bad), std::invalid_argument);
}

}  // namespace
}  // namespace roost::strategy
