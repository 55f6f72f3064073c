// `amoeba refine-check` through the real binary and databases: probes of the finest uniform
// grid set against a refined diagram (a probe that is a refinement point is the same run; a
// probe in a cell left alone is compared with its corners' class, and a difference is counted),
// and the refusals: a probe off the lattice, of another scene, of no group.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "sweep/store.hpp"

namespace {

using namespace sweep_test;
namespace sw = amoeba::sweep;

json refined_base() {
  json base = small_scene(1.0);
  base["mechanics"] = {{"kC", 0.0}, {"k_sigma", 0.0}};
  return base;
}

fs::path probe_sweep(const fs::path& dir, const std::string& name, const json& base, const json& kC,
                     const json& k_sigma, json axes = json::object()) {
  const fs::path file = dir / (name + ".json");
  axes["kC"] = kC;
  axes["k_sigma"] = k_sigma;
  write_text(file, json{{"base", base}, {"axes", axes}}.dump());
  return file;
}

void set_class(const fs::path& db, const std::string& where, const std::string& motility_class) {
  sw::Store store(db, sw::Database::Mode::ReadWrite);
  store.db().exec("UPDATE points SET motility_class = '" + motility_class + "' WHERE " + where);
}

TEST(RefineCheck, ComparesProbesWithTheRefinedDiagramAndRefusesProbesItCannotPlace) {
  TempDir tmp;
  // The refined diagram: a 3 x 3 grid whose top row (kC 0.04) is made another class, refined
  // one level (its two top cells split).
  const fs::path sweep = probe_sweep(tmp.path, "ref", refined_base(), {0.0, 0.02, 0.04},
                                     {-0.02, 0.0, 0.02});
  const fs::path db = tmp.path / "ref.db";
  ASSERT_EQ(run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path).code, 0);
  set_class(db, "kC = 0.04", "persistent_runner");
  ASSERT_EQ(run_amoeba({"resume", "--db", db.string(), "--quiet", "--refine", "1"}, tmp.path).code, 0);

  // Probes at the centres of the four cells: kC 0.03 are refinement points (the same scenes,
  // the same runs); kC 0.01 lie in the bottom cells, left alone. One of these is made to differ.
  const fs::path probes = tmp.path / "probes.db";
  ASSERT_EQ(run_amoeba({"sweep", probe_sweep(tmp.path, "probes", refined_base(), {0.01, 0.03},
                                            {-0.01, 0.01}).string(),
                        "--db", probes.string(), "--quiet"},
                       tmp.path).code, 0);
  set_class(probes, "kC = 0.01 AND k_sigma = 0.01", "circular_runner");
  const auto r = run_amoeba({"refine-check", "--db", db.string(), "--probes", probes.string(),
                             "--refine", "1"},
                            tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("4 probes: 2 are points of the refinement (2 finished with the same class, "
                       "0 not finished yet); 2 lie in cells refinement left alone because their "
                       "corners agree (2 in cells of side 1 of the coarse spacing): **1 agree, 1 differ**"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| - | 0.01 | 0.01 | circular_runner | stationary | coarse cell | DIFFERS |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("| - | 0.03 | -0.01 | stationary | stationary | refinement point | same run |"),
            std::string::npos)
      << r.out;

  // At two levels the probes are still on the lattice (the comparison is the same).
  EXPECT_EQ(run_amoeba({"refine-check", "--db", db.string(), "--probes", probes.string(),
                        "--refine", "2"},
                       tmp.path).code, 0);

  // Refusals, exit 2 and one line naming the key and the probe.
  const auto refused = [&](const fs::path& probe_db, const std::string& levels, const std::string& says) {
    const auto bad = run_amoeba({"refine-check", "--db", db.string(), "--probes", probe_db.string(),
                                 "--refine", levels},
                                tmp.path);
    EXPECT_EQ(bad.code, 2) << bad.err;
    EXPECT_NE(bad.err.find(says), std::string::npos) << bad.err;
    EXPECT_TRUE(bad.out.empty()) << "no partial table: " << bad.out;
  };
  refused(probes, "0", "--refine");
  refused(tmp.path / "none.db", "1", "--probes: no database");
  write_text(tmp.path / "text.db", "not a database");
  refused(tmp.path / "text.db", "1", "--probes: '");
  const fs::path off = tmp.path / "off.db";
  ASSERT_EQ(run_amoeba({"sweep", probe_sweep(tmp.path, "off", refined_base(), {0.005}, {0.0}).string(),
                        "--db", off.string(), "--quiet"},
                       tmp.path).code, 0);
  refused(off, "1", "--probes: probe kC 0.005 k_sigma 0 is not on the lattice of the refined sweep at 1 level(s)");
  json other = refined_base();
  other["time"]["end"] = 2.0;
  const fs::path differs = tmp.path / "differs.db";
  ASSERT_EQ(run_amoeba({"sweep", probe_sweep(tmp.path, "differs", other, {0.01}, {0.01}).string(),
                        "--db", differs.string(), "--quiet"},
                       tmp.path).code, 0);
  refused(differs, "1", "--probes: probe kC 0.01 k_sigma 0.01 (-): its scene differs from the refined "
                        "sweep's in more than kC and k_sigma");
  const fs::path grouped = tmp.path / "grouped.db";
  ASSERT_EQ(run_amoeba({"sweep", probe_sweep(tmp.path, "grouped", refined_base(), {0.01}, {0.01},
                                             {{"/species/a/D", {0.07}}}).string(),
                        "--db", grouped.string(), "--quiet"},
                       tmp.path).code, 0);
  refused(grouped, "1", "--probes: probe kC 0.01 k_sigma 0.01 (0.07) has no group of points in the "
                        "refined sweep");
}

}  // namespace
