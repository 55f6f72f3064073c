// The stationary rule's footprint measure on centre series with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/stationary.hpp"

namespace amoeba::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

// x(t) = A cos(omega t) sampled evenly over whole periods.
std::vector<Vec2> shuttle(double amplitude, int samples) {
  std::vector<Vec2> out;
  for (int k = 0; k < samples; ++k)
    out.emplace_back(amplitude * std::cos(2 * kPi * 7 * (k + 0.5) / samples), 1.0);
  return out;
}

// Each end of a shuttle of amplitude A is inside the disc of radius R while
// A (1 - cos) < R: a fraction acos(1 - R / A) / pi of the time. The middle, which the cell
// passes fastest, is inside while |A cos| < R: (2 / pi) asin(R / A), the smaller of the two
// for a long stroke. A shuttle with A <= R / 2 never leaves any of its points.
TEST(Stationary, TimeInsideOfAShuttleIsTheAnalyticFractionAtItsEnds) {
  const double R = 5;
  const int n = 7000;  // 1000 samples a period: the fraction resolves to 1e-3
  for (double A : {2.6, 3.0, 4.0, 4.8, 5.5, 8.0, 20.0}) {
    const double ends = std::acos(1 - R / A) / kPi;
    const double middle = A > R ? 2 * std::asin(R / A) / kPi : 1.0;
    const double exact = std::min(ends, middle);
    EXPECT_NEAR(time_inside_min(shuttle(A, n), R), exact, 2e-3) << "A = " << A;
  }
  EXPECT_EQ(time_inside_min(shuttle(2.4, n), R), 1.0);
  // The rule's threshold of 1/2 sits at A = R: a stroke of one cell diameter.
  EXPECT_GT(time_inside_min(shuttle(0.98 * R, n), R), 0.5);
  EXPECT_LT(time_inside_min(shuttle(1.02 * R, n), R), 0.5);
}

// A straight run at constant speed over a length D > R: the start (and the end) is covered
// while the cell is within R of it, a fraction R / D.
TEST(Stationary, ARunnerCoversItsPathForRadiusOverLength) {
  const double R = 5, D = 100;
  const int n = 10000;
  std::vector<Vec2> path;
  for (int k = 0; k < n; ++k) path.emplace_back(D * (k + 0.5) / n, -3.0);
  EXPECT_NEAR(time_inside_min(path, R), R / D, 2.0 / n);
  EXPECT_EQ(time_inside_min({}, R), 1.0);
  EXPECT_EQ(time_inside_min({Vec2(1, 2)}, R), 1.0);
}

}  // namespace
}  // namespace amoeba::analysis
