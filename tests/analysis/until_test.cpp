// Thresholds::until: one long run classified as if it had ended at T (the accuracy study's
// run-length axis) sees exactly the snapshots up to T, and nothing after them.
#include <gtest/gtest.h>

#include "analysis/analyze.hpp"
#include "synthetic_run.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::Frame;

// A cell that runs straight at `speed` for 600 s, then stops for 600 s; a snapshot every 10 s.
std::string run_then_stop(double speed) {
  std::vector<Frame> frames;
  for (int k = 0; k <= 120; ++k) {
    Frame f;
    f.t = 10.0 * k;
    f.centre = Vec2(5 + speed * std::min(f.t, 600.0), 5);
    frames.push_back(f);
  }
  const std::string path = synthetic::temp_path("until");
  synthetic::write_run(path, {30, 48}, {4, 1.6, 2}, frames, "finished");
  return path;
}

TEST(AnalyzeUntil, SeesOnlyTheSnapshotsUpToTheGivenTime) {
  const double speed = 0.1;
  const std::string path = run_then_stop(speed);
  Thresholds th;
  th.until = 500;
  const AnalysisResult early = analyze_run(path, th);
  EXPECT_DOUBLE_EQ(early.t1, 500);
  EXPECT_DOUBLE_EQ(early.t0, 0);
  EXPECT_EQ(early.samples, 51u);
  EXPECT_NEAR(early.metrics.mean_speed, speed, 0.02 * speed);  // the stop is not seen
  EXPECT_NEAR(early.metrics.net_displacement, speed * 500, 0.02 * speed * 500);

  // Output-time round-off: a snapshot a hair past T is still T's.
  th.until = 500 - 1e-10;
  EXPECT_EQ(analyze_run(path, th).samples, 51u);

  const AnalysisResult whole = analyze_run(path);  // the last 1000 s: 200..1200
  EXPECT_DOUBLE_EQ(whole.t1, 1200);
  EXPECT_LT(whole.metrics.mean_speed, 0.5 * speed);

  th.until = 1e6;  // beyond the end: the whole run
  EXPECT_EQ(analyze_run(path, th).samples, whole.samples);

  th.until = 40;  // five snapshots: fewer than the classifier needs
  EXPECT_THROW(analyze_run(path, th), std::exception);
}

}  // namespace
}  // namespace amoeba::analysis
