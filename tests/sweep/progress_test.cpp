// The sweep's rate and ETA: read only from whole progress files of the engine, never negative
// or absurd, and "unknown" until measured.
#include <gtest/gtest.h>

#include "sweep/orchestrator/progress.hpp"
#include "sweep/orchestrator/rate.hpp"
#include "sweep/task/run_progress.hpp"

namespace {

using namespace amoeba::sweep;

TEST(ProgressRate, ReadsOnlyWholeProgressFilesOfItsFormat) {
  const auto p = parse_run_progress(
      R"({"format": "amoeba-progress/1", "state": "running", "t": 12.5, "t_start": 10,
          "end": 200, "step": 80, "dt": 0.0125, "reason": ""})");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->state, "running");
  EXPECT_EQ(p->t, 12.5);
  EXPECT_EQ(p->t_start, 10);
  EXPECT_EQ(p->end, 200);
  // Torn, foreign, or nonsense: unknown, never a guess.
  EXPECT_FALSE(parse_run_progress(R"({"format": "amoeba-progress/1", "state": "running", "t": 1)"));
  EXPECT_FALSE(parse_run_progress(R"({"format": "other/1", "state": "running", "t": 1,
                                      "t_start": 0, "end": 2})"));
  EXPECT_FALSE(parse_run_progress(R"({"format": "amoeba-progress/1", "state": "running",
                                      "t": -3, "t_start": 0, "end": 2})"));
  EXPECT_FALSE(parse_run_progress(R"({"format": "amoeba-progress/1", "t": 1, "t_start": 0,
                                      "end": 2})"));
  EXPECT_FALSE(parse_run_progress("t = 10 / 200 s  dt = 0.0125 s"));
  EXPECT_FALSE(parse_run_progress(""));
  const auto unstable = parse_run_progress(
      R"({"format": "amoeba-progress/1", "state": "unstable", "t": 3, "t_start": 0, "end": 9,
          "reason": "diffusion: s negative", "cause": "numerical"})");
  ASSERT_TRUE(unstable);
  EXPECT_EQ(unstable->reason, "diffusion: s negative");
  EXPECT_EQ(unstable->cause, "numerical");
}

TEST(ProgressRate, ThroughputCountsEachAttemptFromWhereItStarted) {
  Throughput t;
  t.started("a", 100);
  t.started("b", 100);
  EXPECT_EQ(t.simulated_s(), 0);
  EXPECT_EQ(t.remaining_in_flight_s(), 200);
  t.observed("a", 0, 30);
  t.observed("b", 60, 70);  // resumed from a checkpoint at 60 s: 10 s simulated, not 70
  EXPECT_EQ(t.simulated_s(), 40);
  EXPECT_EQ(t.remaining_in_flight_s(), 100);
  t.observed("a", 0, 20);  // an older file read late never moves it back
  EXPECT_EQ(t.simulated_s(), 40);
  t.ended("a", true);   // finished: all of 0..100
  t.ended("b", false);  // interrupted: not counted
  EXPECT_EQ(t.simulated_s(), 100);
  EXPECT_EQ(t.remaining_in_flight_s(), 0);
  // Stopped early (its class settled at 400 s of 1000 s): 400 s, not 1000.
  t.started("c", 1000);
  t.observed("c", 0, 350);
  t.observed("c", 300, 360);  // the next piece's progress file begins at its own start
  t.ended("c", true, 400);
  EXPECT_EQ(t.simulated_s(), 500);
}

TEST(ProgressRate, UnknownUntilMeasuredThenPositiveAndBounded) {
  EXPECT_FALSE(estimate(0, 100, 1000).sim_rate);   // nothing simulated yet
  EXPECT_FALSE(estimate(10, 1, 1000).sim_rate);    // a second of wall is noise
  EXPECT_FALSE(estimate(-5, 100, 1000).sim_rate);  // never negative
  const Estimate e = estimate(50, 10, 1000);
  ASSERT_TRUE(e.sim_rate && e.eta_s);
  EXPECT_DOUBLE_EQ(*e.sim_rate, 5);
  EXPECT_DOUBLE_EQ(*e.eta_s, 200);
  EXPECT_DOUBLE_EQ(*estimate(50, 10, -3).eta_s, 0);  // overshoot: done, not negative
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
