// The RD-pattern detector on synthetic kymographs (cortex profiles over time) and polarity
// series: rotation, oscillation, polarisation and none, with periods within 2 %.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/polarity.hpp"
#include "analysis/rd_pattern.hpp"
#include "analysis/synthetic_run.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::kPi;
constexpr int kBins = 64;

// A kymograph row: a von Mises patch of the given amplitude at `angle` on a uniform base.
std::vector<double> profile_row(double angle, double amplitude) {
  std::vector<double> row(kBins);
  for (int b = 0; b < kBins; ++b) {
    const double theta = -kPi + (b + 0.5) * 2 * kPi / kBins;
    row[b] = 0.05 + amplitude * std::exp(4 * (std::cos(theta - angle) - 1));
  }
  return row;
}

struct Series {
  std::vector<double> t;
  std::vector<Vec2> p;
};

Series kymograph(double duration, double dt,
                 const std::function<std::vector<double>(double)>& row) {
  Series s;
  for (double t = 0; t <= duration + 1e-9; t += dt) {
    s.t.push_back(t);
    s.p.push_back(first_angular_mode(row(t)));
  }
  return s;
}

TEST(RdPattern, RotatingKymographPeriodWithin2Percent) {
  for (double period : {90.0, 173.0, 400.0}) {
    const Series s = kymograph(1000, 5, [&](double t) {
      return profile_row(-2 * kPi * t / period + 0.3, 1.0);  // clockwise
    });
    const RdPattern r = detect_rd_pattern(s.t, s.p, Thresholds{});
    EXPECT_EQ(r.kind, "rotation") << "period " << period;
    ASSERT_TRUE(r.period.has_value());
    EXPECT_NEAR(*r.period, period, 0.02 * period);
    EXPECT_GT(r.margin, 0);
  }
}

TEST(RdPattern, OscillatingKymographPeriodWithin2Percent) {
  for (double period : {120.0, 240.0, 333.0}) {
    // A patch appearing alternately on opposite sides: amplitude ~ |cos|, side ~ sign(cos).
    const Series s = kymograph(1000, 4, [&](double t) {
      const double c = std::cos(2 * kPi * t / period);
      return profile_row(0.8 + (c >= 0 ? 0 : kPi), std::abs(c));
    });
    const RdPattern r = detect_rd_pattern(s.t, s.p, Thresholds{});
    EXPECT_EQ(r.kind, "oscillation") << "period " << period;
    ASSERT_TRUE(r.period.has_value());
    EXPECT_NEAR(*r.period, period, 0.02 * period);
    EXPECT_LT(r.features.dip_ratio, Thresholds{}.oscillation_max_dip_ratio);
  }
}

TEST(RdPattern, SinusoidalPolaritySeriesOscillates) {
  Series s;
  const double period = 211;
  for (int k = 0; k <= 300; ++k) {
    s.t.push_back(3.0 * k);
    s.p.push_back(0.7 * std::sin(2 * kPi * s.t.back() / period) *
                  Vec2(std::cos(2.0), std::sin(2.0)));
  }
  const RdPattern r = detect_rd_pattern(s.t, s.p, Thresholds{});
  EXPECT_EQ(r.kind, "oscillation");
  ASSERT_TRUE(r.period.has_value());
  EXPECT_NEAR(*r.period, period, 0.02 * period);
}

TEST(RdPattern, SteadyPatchIsPolarisation) {
  const Series s = kymograph(1000, 10, [](double) { return profile_row(1.3, 1.0); });
  const RdPattern r = detect_rd_pattern(s.t, s.p, Thresholds{});
  EXPECT_EQ(r.kind, "polarisation");
  EXPECT_FALSE(r.period.has_value());
  EXPECT_NEAR(r.features.static_fraction, 1, 1e-12);
}

TEST(RdPattern, UniformCortexIsNone) {
  const Series s = kymograph(1000, 10, [](double t) {
    return profile_row(0.01 * t, 0.005);  // a trace of a patch on a uniform cortex
  });
  const RdPattern r = detect_rd_pattern(s.t, s.p, Thresholds{});
  EXPECT_EQ(r.kind, "none");
  EXPECT_GT(r.margin, 0);
}

}  // namespace
}  // namespace amoeba::analysis
