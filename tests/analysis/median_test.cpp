// The two medians: the textbook one (reports, claims) and the upper one of the RD-pattern rules.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "analysis/median.hpp"

namespace amoeba::analysis {
namespace {

TEST(Median, IsTheMiddleValueOrTheMeanOfTheTwoMiddleOnesOverFiniteValues) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(median({1, NAN, 5, inf, 3}), 3) << "non-finite values are left out";
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(median({NAN})));
}

TEST(Median, TheUpperMedianIsTheUpperOfTheTwoMiddleValues) {
  EXPECT_EQ(upper_median({3, 1, 2}), 2);
  EXPECT_EQ(upper_median({4, 1, 3, 2}), 3);
  EXPECT_EQ(upper_median({}), 0);
}

}  // namespace
}  // namespace amoeba::analysis
