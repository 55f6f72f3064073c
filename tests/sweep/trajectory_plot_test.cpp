// `amoeba plot trajectory` at the two ends of the path lengths a gallery shows, on synthetic run
// files: a runner that covers 500 um (its cells would be dots on the path's scale, so a second
// panel shows their shapes) and a cell that stays put (the axes still hold the whole cell, and
// its eight snapshots, all at one place, share one time label instead of a stack of eight).
#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/synthetic_run.hpp"
#include "helpers.hpp"

namespace {

using namespace sweep_test;
namespace syn = amoeba::analysis::synthetic;

fs::path synthetic_run(const fs::path& dir, double speed) {
  const syn::Box box{30, 48};
  syn::Program program;
  program.velocity = [speed](double) { return amoeba::analysis::Vec2(speed, 0.2 * speed); };
  program.patch_angle = [](double) { return 0.2; };
  program.patch_strength = [](double) { return 1.0; };
  const auto frames = syn::run_program(program, {15, 15}, true, box, 10, 1000);
  const fs::path run = dir / "run.h5";
  syn::write_run(run.string(), box, {4, 1.3, 1.5}, frames);
  return run;
}

json trajectory(const fs::path& dir, const fs::path& run) {
  const auto r =
      run_amoeba({"plot", "trajectory", run.string(), "-o", (dir / "t.png").string()}, dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "t.png"));
  json f = r.code == 0 ? json::parse(r.out) : json::object();
  for (const char* key : {"xlim", "ylim", "margin", "content_extent", "contours", "shapes_panel",
                          "time_labels", "text_overlaps", "axes_labelled"})
    if (!f.contains(key)) ADD_FAILURE() << key << " missing: " << f;
  return f;
}

double span(const json& lim) {
  return lim[1].get<double>() - lim[0].get<double>();
}

// The axes hold the path and every contour, and are no wider than those with their margin (the
// shorter side may be widened to half the longer, no more).
void expect_scaled_to_content(const json& f) {
  const json& c = f["content_extent"];
  const double margin = f["margin"];
  EXPECT_LE(f["xlim"][0].get<double>(), c[0].get<double>() - margin + 1e-9) << f;
  EXPECT_GE(f["xlim"][1].get<double>(), c[1].get<double>() + margin - 1e-9) << f;
  EXPECT_LE(f["ylim"][0].get<double>(), c[2].get<double>() - margin + 1e-9) << f;
  EXPECT_GE(f["ylim"][1].get<double>(), c[3].get<double>() + margin - 1e-9) << f;
  const double longest =
      std::max(c[1].get<double>() - c[0].get<double>(), c[3].get<double>() - c[2].get<double>()) +
      2 * margin;
  EXPECT_NEAR(std::max(span(f["xlim"]), span(f["ylim"])), longest, 1e-9) << f;
  EXPECT_GE(std::min(span(f["xlim"]), span(f["ylim"])), 0.5 * longest - 1e-9) << f;
}

TEST(TrajectoryPlot, ALongRunGetsItsCellShapesAtAReadableScale) {
  TempDir tmp;
  const json f = trajectory(tmp.path, synthetic_run(tmp.path, 0.5));
  if (::testing::Test::HasFailure()) return;
  EXPECT_GT(span(f["xlim"]), 450) << f;
  expect_scaled_to_content(f);
  EXPECT_EQ(f["shapes_panel"], true) << f;
  EXPECT_EQ(f["time_labels"]["placed"].get<int>() + f["time_labels"]["removed"].get<int>(),
            2 * f["contours"].get<int>())
      << f;  // each snapshot labelled on the path and under its shape
  EXPECT_EQ(f["text_overlaps"], 0) << f["overlapping_texts"];
  EXPECT_EQ(f["axes_labelled"], true) << f["unlabelled_axes"];
}

TEST(TrajectoryPlot, AStationaryCellIsShownWholeUnderOneTimeLabel) {
  TempDir tmp;
  const json f = trajectory(tmp.path, synthetic_run(tmp.path, 0.0));
  if (::testing::Test::HasFailure()) return;
  EXPECT_EQ(f["shapes_panel"], false) << f;
  // The cell (radius 4, aspect 1.3) lies inside the axes.
  EXPECT_GT(std::min(span(f["xlim"]), span(f["ylim"])), 8) << f;
  expect_scaled_to_content(f);
  EXPECT_LT(span(f["xlim"]), 20) << f;
  // Its eight snapshots at one place share one label, not eight stacked.
  EXPECT_EQ(f["time_labels"]["texts"], json({"0-1000 s"})) << f;
  EXPECT_EQ(f["time_labels"]["removed"], 0) << f;
  EXPECT_EQ(f["text_overlaps"], 0) << f["overlapping_texts"];
  EXPECT_EQ(f["axes_labelled"], true) << f["unlabelled_axes"];
}

}  // namespace
