// Unwrapping across the periodic box, velocity, path measures, turning rate and the VACF.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/synthetic_run.hpp"
#include "analysis/trajectory.hpp"
#include "analysis/vacf.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::kPi;

TEST(Trajectory, UnwrapFollowsManyBoxCrossings) {
  const double L = 20;
  std::vector<double> t;
  std::vector<Vec2> truth, wrapped;
  for (int k = 0; k <= 400; ++k) {
    t.push_back(k);
    // 0.9 um per sample diagonally: about 25 crossings in x and 13 in y.
    truth.emplace_back(3 + 1.25 * k, -7 - 0.65 * k + std::sin(0.1 * k));
    wrapped.emplace_back(wrap(truth.back().x(), L), wrap(truth.back().y(), L));
  }
  const std::vector<Vec2> x = unwrap(wrapped, L);
  for (std::size_t k = 0; k < x.size(); ++k)
    ASSERT_NEAR((x[k] - x[0] - (truth[k] - truth[0])).norm(), 0, 1e-9) << "sample " << k;
  const PathMeasures p = path_measures(t, x, velocities(t, x));
  EXPECT_NEAR(p.net_displacement, (truth.back() - truth.front()).norm(), 1e-9);
}

TEST(Trajectory, StraightRunMeasures) {
  std::vector<double> t;
  std::vector<Vec2> x;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(5.0 * k);
    x.emplace_back(0.1 * 5 * k * std::cos(0.3), 0.1 * 5 * k * std::sin(0.3));
  }
  const auto v = velocities(t, x);
  const PathMeasures p = path_measures(t, x, v);
  EXPECT_NEAR(p.mean_speed, 0.1, 1e-12);
  EXPECT_NEAR(p.straightness, 1, 1e-12);
  EXPECT_NEAR(p.path_length, 50, 1e-9);
  const Turning turn = turning(t, v);
  EXPECT_NEAR(turn.mean_abs_rate, 0, 1e-12);
  const Vacf c = vacf(t, v, 0.5);
  EXPECT_NEAR(c.minimum, 1, 1e-12);
  EXPECT_FALSE(c.first_zero.has_value());
}

TEST(Vacf, CircleGivesCosineAndTheTurningRateGivesThePeriod) {
  const double radius = 12, period = 317, dt = 4;
  const double omega = 2 * kPi / period;
  std::vector<double> t;
  std::vector<Vec2> x;
  for (int k = 0; k <= 250; ++k) {
    t.push_back(dt * k);
    x.emplace_back(radius * std::cos(omega * t.back()), radius * std::sin(omega * t.back()));
  }
  const auto v = velocities(t, x);
  const Vacf c = vacf(t, v, 0.5);
  for (std::size_t j = 0; j < c.values.size(); ++j)
    EXPECT_NEAR(c.values[j], std::cos(omega * dt * j), 0.02) << "lag " << j * dt;
  ASSERT_TRUE(c.first_zero.has_value());
  EXPECT_NEAR(*c.first_zero, period / 4, 0.02 * period / 4);
  EXPECT_NEAR(c.minimum, -1, 0.02);
  const Turning turn = turning(t, v);
  EXPECT_NEAR(2 * kPi / turn.mean_rate, period, 0.02 * period);
  EXPECT_LT(turn.rate_cv, 0.1);  // only the one-sided end differences deviate
  EXPECT_NEAR(turn.turns, 1000.0 / period, 0.02);
  const PathMeasures p = path_measures(t, x, v);
  EXPECT_NEAR(p.mean_speed, omega * radius, 0.01 * omega * radius);
}

TEST(Vacf, CellAtRestHasZeroCorrelation) {
  const std::vector<double> t{0, 1, 2, 3, 4};
  const std::vector<Vec2> v(5, Vec2::Zero());
  const Vacf c = vacf(t, v, 0.5);
  ASSERT_FALSE(c.values.empty());
  EXPECT_EQ(c.values[0], 1);
  EXPECT_EQ(c.values.back(), 0);
  EXPECT_FALSE(c.first_zero.has_value());
  EXPECT_FALSE(std::isfinite(turning(t, v).rate_cv));
}

}  // namespace
}  // namespace amoeba::analysis
