// The sweep's rate and ETA: read only from whole engine progress lines, never negative or
// absurd, and "unknown" until measured.
#include <gtest/gtest.h>

#include "sweep/progress.hpp"
#include "sweep/rate.hpp"

namespace {

using namespace amoeba::sweep;

TEST(ProgressRate, ReadsTheLastWholeProgressLineNotDt) {
  const std::string log =
      "t = 10 / 200 s  dt = 0.0125 s  80 steps/s  ETA 0m30s\n"
      "t = 12.5 / 200 s  dt = 0.0125 s  80 steps/s  ETA 0m28s\n";
  EXPECT_EQ(last_progress_time(log, true), 12.5);
  // A tail cut inside a line: its first (partial) line, " = 0.0125 s ...", is not read.
  EXPECT_EQ(last_progress_time("t = 0.0125 s  80 steps/s\n", false), std::nullopt);
  EXPECT_EQ(last_progress_time("5 / 200 s  dt = 0.01 s\nt = 6 / 200 s  dt = 0.01 s", false), 6.0);
  // Other engine lines, and a bare "t = " without " / END s", are not progress.
  EXPECT_EQ(last_progress_time("amoeba run: finished t = 200 s in 9 steps\n", true), std::nullopt);
  EXPECT_EQ(last_progress_time("  dt = 0.5 s\n", true), std::nullopt);
  EXPECT_EQ(last_progress_time("t = -3 / 200 s\nt = nan / 200 s\n", true), std::nullopt);
  EXPECT_EQ(last_progress_time("", true), std::nullopt);
}

TEST(ProgressRate, UnknownUntilMeasuredThenPositiveAndBounded) {
  EXPECT_FALSE(estimate(0, 100, 1000).sim_rate);        // nothing simulated yet
  EXPECT_FALSE(estimate(10, 1, 1000).sim_rate);         // a second of wall is noise
  EXPECT_FALSE(estimate(-5, 100, 1000).sim_rate);       // never negative
  const Estimate e = estimate(50, 10, 1000);
  ASSERT_TRUE(e.sim_rate && e.eta_s);
  EXPECT_DOUBLE_EQ(*e.sim_rate, 5);
  EXPECT_DOUBLE_EQ(*e.eta_s, 200);
  EXPECT_DOUBLE_EQ(*estimate(50, 10, -3).eta_s, 0);     // overshoot: done, not negative
  // An 80000-hour first guess is reported as unknown, not printed.
  const Estimate slow = estimate(1e-3, 10, 1e6);
  EXPECT_TRUE(slow.sim_rate);
  EXPECT_FALSE(slow.eta_s);
}

TEST(ProgressRate, TheBarSaysUnknown) {
  ProgressState s;
  s.total = 4;
  EXPECT_NE(render_progress(s, 10).find("unknown sim s/s | ETA unknown"), std::string::npos)
      << render_progress(s, 10);
  s.sim_rate = 2.5;
  s.eta_s = 125;
  EXPECT_NE(render_progress(s, 10).find("2.5 sim s/s | ETA 2m05s"), std::string::npos)
      << render_progress(s, 10);
}

}  // namespace
