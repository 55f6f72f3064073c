// sweep/report/plot_chemotaxis.py on a real (small) chemotaxis sweep: a table row per cue steepness
// and a picture; a sweep without the g = 0 reference it measures against is refused by name.
#include <gtest/gtest.h>

#include "helpers.hpp"

namespace {

using namespace sweep_test;

// Runs the figure script to completion.
Result run_script(const std::vector<std::string>& args, const fs::path& scratch) {
  std::vector<std::string> argv = {
      "/usr/bin/python3", std::string(AMOEBA_SOURCE_DIR) + "/sweep/report/plot_chemotaxis.py"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv, scratch, 120);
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
  const auto r = run_script({"--db", db.string(), "-o", png.string(), "--smooth", "2"}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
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

TEST(ChemotaxisPlot, ASweepWithoutTheReferenceRunIsRefusedByName) {
  TempDir tmp;
  const fs::path db = chemotaxis_db(tmp.path, {0.05});
  const fs::path png = tmp.path / "chemo.png";
  const auto r = run_script({"--db", db.string(), "-o", png.string(), "--smooth", "2"}, tmp.path);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("no point at g = 0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
