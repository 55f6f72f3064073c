// `amoeba plot chemotaxis` on a real (small) chemotaxis sweep: a table row per cue steepness and a
// picture; a sweep without the g = 0 reference it measures against, or over another axis, is
// refused by name (exit 2) with nothing written.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace {

using namespace sweep_test;

Result plot(const fs::path& db, const fs::path& png, const fs::path& scratch) {
  return run_amoeba(
      {"plot", "chemotaxis", "--db", db.string(), "-o", png.string(), "--smooth", "2"}, scratch,
      120);
}

fs::path chemotaxis_db(const fs::path& dir, const json& gs) {
  json base = small_scene(20.0);
  base["effects"]["comoving"] = json::object();
  base["effects"]["chemotaxis"] = {{"angle", -0.96}};
  const fs::path sweep = dir / "chemo.json", db = dir / "chemo.db";
  write_text(sweep, json{{"base", base}, {"axes", {{"/effects/chemotaxis/g", gs}}}}.dump());
  const auto r = run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, dir);
  EXPECT_EQ(r.code, 0) << r.err;
  return db;
}

TEST(ChemotaxisPlot, OneRowPerCueAndAPictureAgainstTheRunWithoutACue) {
  TempDir tmp;
  const fs::path db = chemotaxis_db(tmp.path, {0.0, 0.05});
  const fs::path png = tmp.path / "chemo.png";
  const auto r = plot(db, png, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  // A running average longer than half the 20 s runs leaves no velocity to read: refused first.
  const auto long_average = run_amoeba({"plot", "chemotaxis", "--db", db.string(), "-o",
                                        (tmp.path / "x.png").string(), "--smooth", "15"},
                                       tmp.path, 120);
  EXPECT_EQ(long_average.code, 2) << long_average.err;
  EXPECT_NE(long_average.err.find("--smooth: must be below half the shortest run (20 s)"),
            std::string::npos)
      << long_average.err;
  EXPECT_FALSE(fs::exists(tmp.path / "x.png"));
  EXPECT_NE(r.out.find("| g (1/um) | final angle to cue (deg) |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n| 0 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n| 0.05 |"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 10000u);
  EXPECT_EQ(read_text(png).substr(1, 3), "PNG");
  // After the table, the guard's line: every axis labelled, no text over another.
  const std::string out = r.out.substr(0, r.out.find_last_not_of('\n') + 1);
  const json facts = json::parse(out.substr(out.rfind('\n') + 1), nullptr, false);
  ASSERT_TRUE(facts.is_object() && facts.contains("text_overlaps")) << r.out;
  EXPECT_EQ(facts["axes_labelled"], true) << facts["unlabelled_axes"];
  EXPECT_EQ(facts["text_overlaps"], 0) << facts["overlapping_texts"];
}

TEST(ChemotaxisPlot, ASweepWithoutTheReferenceRunOrOverAnotherAxisIsRefusedByName) {
  TempDir tmp;
  const fs::path png = tmp.path / "chemo.png";
  const fs::path db = chemotaxis_db(tmp.path, {0.05});
  auto r = plot(db, png, tmp.path);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, "--db: no point at g = 0 to measure the deflection against\n");
  EXPECT_FALSE(fs::exists(png));
  // A sweep over something else.
  const fs::path other = tmp.path / "other.json", other_db = tmp.path / "other.db";
  write_text(other, json{{"base", small_scene(4.0)}, {"axes", {{"/species/a/D", {0.07}}}}}.dump());
  ASSERT_EQ(
      run_amoeba({"sweep", other.string(), "--db", other_db.string(), "--quiet"}, tmp.path).code,
      0);
  r = plot(other_db, png, tmp.path);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("has no axis /effects/chemotaxis/g"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
  // Options of other plots.
  expect_refused({"plot", "chemotaxis", "--db", db.string(), "-o", png.string(), "--kC", "0"},
                 tmp.path, "--from, --kC: only for rd-period");
  expect_refused(
      {"plot", "phase-diagram", "--db", db.string(), "-o", png.string(), "--within", "10"},
      tmp.path, "--within, --smooth: only for chemotaxis");
}

}  // namespace
