// `amoeba plot rd-period` (the paper's Fig. 5D) on a database whose points hold synthetic run
// files with a known RD period: the plot reads each run over [--from, end] and draws the period
// it finds, one series per profile; a static pattern has no period and is drawn apart from the
// periods, never as 0 s.
#include <gtest/gtest.h>

#include "analysis/synthetic_run.hpp"
#include "helpers.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/store/store.hpp"

namespace {

using namespace sweep_test;
namespace sw = amoeba::sweep;
namespace syn = amoeba::analysis::synthetic;

// The rotation start's period falls with k_sigma; the oscillation start's patch stays put.
double period_of(double k_sigma) {
  return 150 - 1000 * k_sigma;
}

fs::path database(const fs::path& dir) {
  const fs::path db = dir / "fig5d.db";
  sw::Store store(db, sw::Database::Mode::ReadWrite);
  const auto plan = sw::parse_plan(json::parse(R"({
      "base": {"mechanics": {"kC": 0, "k_sigma": 0}, "time": {"end": 1300}},
      "axes": {"profile": ["rotation", "oscillation"], "k_sigma": [-0.05, 0, 0.05]}})"),
                                   dir, "fig5d");
  const auto points = plan.points();
  store.add_points(points, dir / "fig5d.runs");
  for (const auto& p : points) {
    const double ks = p.scene["mechanics"]["k_sigma"].get<double>();
    const bool rotating = p.scene["initial"]["profile"] == "rotation";
    std::vector<syn::Frame> frames;
    double angle = 0;
    for (int i = 0; i <= 130; ++i) {
      syn::Frame f;
      f.t = 10.0 * i;
      f.centre = amoeba::analysis::Vec2(15, 15);
      // Before 900 s the patch turns at another rate: only the window's period may show.
      const double T = f.t < 900 ? 400 : period_of(ks);
      f.patch_angle = rotating ? angle : 0.3;
      angle += 2 * syn::kPi * 10.0 / T;
      frames.push_back(f);
    }
    const fs::path run_dir = dir / "fig5d.runs" / p.id;
    fs::create_directories(run_dir);
    syn::write_run((run_dir / "run.h5").string(), {30, 48}, {4, 1, 2}, frames);
    store.update(p.id, {{"state", "finished"}, {"sim_end", 1300.0}, {"run_dir", run_dir.string()}});
  }
  return db;
}

TEST(RdPeriodPlot, DrawsTheWindowsPeriodPerProfileAndStaticPatternsWithoutOne) {
  TempDir tmp;
  const fs::path db = database(tmp.path), png = tmp.path / "fig5d.png";
  const auto r = run_amoeba(
      {"plot", "rd-period", "--db", db.string(), "-o", png.string(), "--from", "900"}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const json drawn = json::parse(r.out);
  EXPECT_EQ(drawn["points"], 6);
  EXPECT_EQ(drawn["with_period"], 3) << r.out;
  EXPECT_EQ(drawn["patterns"]["rotation"], 3) << r.out;
  const json& rotation = drawn["series"]["rotation"];
  ASSERT_EQ(rotation.size(), 3u) << r.out;
  for (const auto& kp : rotation) {
    const double ks = kp[0], T = kp[1];
    EXPECT_NEAR(T, period_of(ks), 0.03 * period_of(ks)) << "k_sigma " << ks;
  }
  EXPECT_TRUE(drawn["series"]["oscillation"].empty()) << r.out;
  // The static patterns have no period: they are in a row of their own, and the period axis
  // holds only periods (none at 0 s).
  for (const char* key :
       {"no_period_row", "no_period", "period_axis_values", "axes_labelled", "text_overlaps"})
    ASSERT_TRUE(drawn.contains(key)) << key << " missing: " << r.out;
  EXPECT_EQ(drawn["no_period_row"], true) << r.out;
  EXPECT_EQ(drawn["no_period"]["oscillation"].size(), 3u) << r.out;
  EXPECT_FALSE(drawn["no_period"].contains("rotation")) << r.out;
  ASSERT_EQ(drawn["period_axis_values"].size(), 3u) << r.out;
  for (const auto& T : drawn["period_axis_values"]) EXPECT_GT(T.get<double>(), 0) << r.out;
  EXPECT_EQ(drawn["axes_labelled"], true) << drawn["unlabelled_axes"];
  EXPECT_EQ(drawn["text_overlaps"], 0) << drawn["overlapping_texts"];
  ASSERT_TRUE(fs::exists(png));
  EXPECT_EQ(read_text(png).substr(1, 3), "PNG");
  EXPECT_FALSE(fs::exists(tmp.path / ".fig5d.partial.png"));

  // A window no run reaches is refused by name, and nothing is written.
  const fs::path none = tmp.path / "none.png";
  const auto late = run_amoeba(
      {"plot", "rd-period", "--db", db.string(), "-o", none.string(), "--from", "5000"}, tmp.path);
  EXPECT_EQ(late.code, 2) << late.err;
  EXPECT_NE(late.err.find("--from"), std::string::npos) << late.err;
  EXPECT_FALSE(fs::exists(none));
  const auto misplaced = run_amoeba(
      {"plot", "phase-diagram", "--db", db.string(), "-o", none.string(), "--from", "900"},
      tmp.path);
  EXPECT_EQ(misplaced.code, 2);
}

}  // namespace
