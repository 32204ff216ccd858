// The nearest-rank percentile of the match statistics and the benchmarks.
#include "pbs/core/percentile.h"

#include "test_util.h"

namespace pbs {
namespace {

TEST(Percentile, IsTheNearestRank) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);  // 1..100, reversed
  EXPECT_EQ(Percentile(v, 0.99), 100);            // index 99
  EXPECT_EQ(Percentile(v, 0.50), 51);             // index 50
  EXPECT_EQ(Percentile(v, 0.0), 1);
  EXPECT_EQ(Percentile(v, 1.0), 100);  // clamped to the last
  std::vector<float> few = {3, 1, 2};
  EXPECT_EQ(Percentile(few, 0.99), 3.0f);  // floor(2.97) = 2
  EXPECT_EQ(Percentile(few, 0.5), 2.0f);   // floor(1.5) = 1
  std::vector<double> none;
  EXPECT_EQ(Percentile(none, 0.99), 0.0);
}

}  // namespace
}  // namespace pbs
