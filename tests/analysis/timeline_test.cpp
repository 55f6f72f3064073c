// The class timeline: sliding windows over the analysed span, each classified on its own, so a
// run that changes class shows when.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/analyze.hpp"
#include "analysis/synthetic_run.hpp"
#include "analysis/timeline.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::Frame;
using synthetic::kPi;

TEST(Timeline, WindowsStartEveryStepAndNeverReachPastTheEnd) {
  std::vector<double> t;
  for (int i = 0; i <= 200; ++i) t.push_back(5.0 * i);  // 0 .. 1000 s
  const auto w = timeline_windows(t, {});
  ASSERT_EQ(w.size(), 15u);                                               // starts 0, 50, ..., 700
  EXPECT_EQ(w.front(), std::make_pair(std::size_t{0}, std::size_t{61}));  // 0 .. 300 s
  EXPECT_EQ(w.back(), std::make_pair(std::size_t{140}, std::size_t{201}));  // 700 .. 1000 s
  for (std::size_t j = 1; j < w.size(); ++j) EXPECT_EQ(w[j].first - w[j - 1].first, 10u);
  // A span shorter than one window has none; a window with too few snapshots is left out.
  EXPECT_TRUE(timeline_windows({0, 100, 200}, {}).empty());
  Thresholds sparse;
  sparse.min_samples = 100;
  EXPECT_TRUE(timeline_windows(t, sparse).empty());
}

// Stationary (jitter well inside the cell, a rotating patch) until 600 s, then a straight run
// at 0.1 um/s with a static patch in front. The whole window [200, 1200] s is not stationary
// (the path leaves the cell); the timeline says stationary for every window that ends by
// 600 s and persistent runner for every window that starts at 600 s or later.
TEST(Timeline, ARunThatChangesClassAtAKnownTimeShowsTheChangeThere) {
  const synthetic::Box box{30, 48};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double heading = 0.3, speed = 0.1, change = 600;
  std::vector<Frame> frames;
  const Vec2 rest(12, 15);
  for (double t = 0; t <= 1200 + 1e-9; t += 10) {
    Frame f;
    f.t = t;
    if (t < change) {
      f.centre = rest + 0.5 * Vec2(unit(rng), unit(rng));
      f.patch_angle = 2 * kPi * t / 150;
    } else {
      f.centre = rest + speed * (t - change) * Vec2(std::cos(heading), std::sin(heading));
      f.patch_angle = heading;
      f.body_angle = heading;
    }
    f.origin = synthetic::co_moving_origin(f.centre, box);
    frames.push_back(f);
  }
  const std::string path = synthetic::temp_path("timeline_change");
  synthetic::write_run(path, box, {4, 1, 2}, frames);
  const AnalysisResult r = analyze_run(path);
  EXPECT_NE(r.classification.motility_class, "stationary");
  ASSERT_EQ(r.timeline.size(), 15u);  // [200, 500] .. [900, 1200]
  int before = 0, after = 0;
  for (const auto& w : r.timeline) {
    if (w.t1 <= change) {
      EXPECT_EQ(w.motility_class, "stationary") << w.t0 << "-" << w.t1;
      ++before;
    }
    if (w.t0 >= change) {
      EXPECT_EQ(w.motility_class, "persistent_runner") << w.t0 << "-" << w.t1;
      ++after;
    }
  }
  EXPECT_EQ(before, 3);  // windows starting at 200, 250, 300
  EXPECT_EQ(after, 7);   // starting at 600 .. 900
  // The literal reading of stationary reads each window's own fields: the same timeline.
  Thresholds literal;
  literal.stationary_literal = true;
  const AnalysisResult lit = analyze_run(path, literal);
  ASSERT_EQ(lit.timeline.size(), r.timeline.size());
  for (std::size_t j = 0; j < lit.timeline.size(); ++j)
    EXPECT_EQ(lit.timeline[j].motility_class, r.timeline[j].motility_class) << j;
  // It is in the analysis' JSON output, window by window.
  const auto j = r.to_json();
  ASSERT_EQ(j["timeline"].size(), 15u);
  EXPECT_EQ(j["timeline"][0]["motility_class"], "stationary");
  EXPECT_EQ(j["timeline"][14]["motility_class"], "persistent_runner");
  EXPECT_DOUBLE_EQ(j["timeline"][14]["t1"].get<double>(), 1200);
}

}  // namespace
}  // namespace amoeba::analysis
