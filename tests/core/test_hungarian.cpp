#include <algorithm>
#include <numeric>
#include <random>

#include "pbs/core/hungarian.h"
#include "test_util.h"

namespace pbs {
namespace {

// Brute force: every injective map of the smaller side into the larger.
double BruteForce(const std::vector<double>& cost, int rows, int cols) {
  const int k = std::min(rows, cols);
  std::vector<int> big(std::max(rows, cols));
  std::iota(big.begin(), big.end(), 0);
  double best = 1e300;
  do {
    double total = 0;
    for (int i = 0; i < k; ++i)
      total += rows <= cols ? cost[i * cols + big[i]] : cost[big[i] * cols + i];
    best = std::min(best, total);
  } while (std::next_permutation(big.begin(), big.end()));
  return best;
}

TEST(Hungarian, EqualsBruteForceOnRandomMatricesUpTo8x8) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(0, 20);
  Hungarian h;
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 1 + trial % 8, cols = 1 + (trial / 8) % 8;
    std::vector<double> cost(rows * cols);
    for (auto& c : cost) c = (trial % 5 == 0) ? std::round(u(rng) / 5) : u(rng);  // ties too
    const auto& a = h.Solve(cost, rows, cols);
    ASSERT_EQ(static_cast<int>(a.size()), rows);
    // A valid assignment: each row at most one column, each column at most once.
    std::vector<int> seen(cols, 0);
    int assigned = 0;
    for (int r = 0; r < rows; ++r)
      if (a[r] >= 0) {
        ASSERT_LT(a[r], cols);
        ++seen[a[r]];
        ++assigned;
      }
    EXPECT_EQ(assigned, std::min(rows, cols));
    for (int c : seen) EXPECT_LE(c, 1);
    EXPECT_NEAR(h.total(), BruteForce(cost, rows, cols), 1e-9) << rows << "x" << cols;
  }
}

TEST(Hungarian, MoreRobotsThanTasksLeavesTheFarthestOut) {
  Hungarian h;
  // 3 robots, 2 zones; robot 1 is far from both.
  const auto& a = h.Solve({1, 5, 50, 60, 5, 1}, 3, 2);
  EXPECT_EQ(a[0], 0);
  EXPECT_EQ(a[1], -1);
  EXPECT_EQ(a[2], 1);
}

TEST(Hungarian, EmptyAndDeterministic) {
  Hungarian h;
  EXPECT_TRUE(h.Solve({}, 0, 3).empty());
  const std::vector<double> ties(16, 1.0);
  const std::vector<int> first = h.Solve(ties, 4, 4);
  EXPECT_EQ(h.Solve(ties, 4, 4), first);
}

}  // namespace
}  // namespace pbs
