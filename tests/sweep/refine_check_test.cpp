// `amoeba refine-check` through the real binary and databases: probes of the finest uniform
// grid set against a refined diagram (a probe that is a refinement point is the same run; a
// probe in a cell left alone is compared with its corners' class, and a difference is counted),
// and the refusals: a probe off the lattice, of another scene, of no group; a sweep file
// changed since the sweep.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "sweep/store/store.hpp"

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
  const fs::path sweep =
      probe_sweep(tmp.path, "ref", refined_base(), {0.0, 0.02, 0.04}, {-0.02, 0.0, 0.02});
  const fs::path db = tmp.path / "ref.db";
  ASSERT_EQ(run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path).code,
            0);
  set_class(db, "kC = 0.04", "persistent_runner");
  ASSERT_EQ(run_amoeba({"resume", "--db", db.string(), "--quiet", "--refine", "1"}, tmp.path).code,
            0);

  // Probes at the centres of the four cells: kC 0.03 are refinement points (the same scenes,
  // the same runs); kC 0.01 lie in the bottom cells, left alone. One of these is made to differ.
  const fs::path probes = tmp.path / "probes.db";
  ASSERT_EQ(
      run_amoeba(
          {"sweep",
           probe_sweep(tmp.path, "probes", refined_base(), {0.01, 0.03}, {-0.01, 0.01}).string(),
           "--db", probes.string(), "--quiet"},
          tmp.path)
          .code,
      0);
  set_class(probes, "kC = 0.01 AND k_sigma = 0.01", "circular_runner");
  const auto check = [&](const fs::path& probe_db, const std::string& levels) {
    const auto r = run_amoeba(
        {"refine-check", "--db", db.string(), "--probes", probe_db.string(), "--refine", levels},
        tmp.path);
    EXPECT_EQ(r.code, 0) << r.err;
    return r.out;
  };
  const std::string out = check(probes, "1");
  EXPECT_NE(out.find("4 probes: 2 are points of the refinement (2 finished with the same class, 0 "
                     "with another, 0 not run yet); 2 lie in cells refinement left alone because "
                     "their corners agree (2 in cells of side 1 of the coarse spacing): **1 agree, "
                     "1 differ**."),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("| - | 0.01 | 0.01 | circular_runner | stationary | coarse cell | DIFFERS |"),
            std::string::npos)
      << out;
  EXPECT_NE(
      out.find("| - | 0.03 | -0.01 | stationary | stationary | refinement point | same run |"),
      std::string::npos)
      << out;
  // At two levels the same probes are on the lattice and the comparison is the same.
  const auto body = [](const std::string& text) { return text.substr(text.find("\n\n")); };
  EXPECT_EQ(body(check(probes, "2")), body(out));

  // A failed probe is left out; a refinement point that fails no longer predicts; one still
  // to run is the same scene.
  {
    sw::Store store(probes, sw::Database::Mode::ReadWrite);
    store.db().exec("UPDATE points SET state = 'failed' WHERE kC = 0.01 AND k_sigma = 0.01");
  }
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    store.db().exec("UPDATE points SET state = 'failed' WHERE kC = 0.03 AND k_sigma = -0.01");
    store.db().exec(
        "UPDATE points SET state = 'pending', motility_class = NULL "
        "WHERE kC = 0.03 AND k_sigma = 0.01");
  }
  const std::string changed = check(probes, "1");
  EXPECT_NE(
      changed.find("3 probes (left out: 0 not finished, 1 failed): 1 are points of the "
                   "refinement (0 finished with the same class, 0 with another, 1 not run "
                   "yet); 1 lie in cells refinement left alone because their corners agree "
                   "(1 in cells of side 1 of the coarse spacing): **1 agree, 0 differ**; 1 lie "
                   "where the refined diagram has only failed runs."),
      std::string::npos)
      << changed;

  // A probe of the 2-level lattice in a split cell: at 1 level its children were never added.
  const fs::path deeper = tmp.path / "deeper.db";
  ASSERT_EQ(run_amoeba({"sweep",
                        probe_sweep(tmp.path, "deeper", refined_base(), {0.035}, {-0.015}).string(),
                        "--db", deeper.string(), "--quiet"},
                       tmp.path)
                .code,
            0);
  EXPECT_NE(check(deeper, "2")
                .find("1 probe: 0 are points of the refinement (0 finished with the same "
                      "class, 0 with another, 0 not run yet); 0 lie in cells refinement "
                      "left alone because their corners agree; 1 lie in cells with a "
                      "corner never added (refined to fewer levels than 2?)."),
            std::string::npos)
      << check(deeper, "2");

  // Refusals, exit 2 and one line naming the key and the probe.
  const auto refused = [&](const fs::path& probe_db, const std::string& levels,
                           const std::string& says) {
    const auto bad = run_amoeba(
        {"refine-check", "--db", db.string(), "--probes", probe_db.string(), "--refine", levels},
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
  ASSERT_EQ(
      run_amoeba({"sweep", probe_sweep(tmp.path, "off", refined_base(), {0.005}, {0.0}).string(),
                  "--db", off.string(), "--quiet"},
                 tmp.path)
          .code,
      0);
  refused(off, "1",
          "--probes: probe kC 0.005 k_sigma 0 is not on the lattice of the refined sweep at 1 "
          "level(s)");
  json other = refined_base();
  other["time"]["end"] = 2.0;
  const fs::path differs = tmp.path / "differs.db";
  ASSERT_EQ(run_amoeba({"sweep", probe_sweep(tmp.path, "differs", other, {0.01}, {0.01}).string(),
                        "--db", differs.string(), "--quiet"},
                       tmp.path)
                .code,
            0);
  refused(differs, "1",
          "--probes: probe kC 0.01 k_sigma 0.01 (-): its scene differs from the refined "
          "sweep's in more than kC and k_sigma");
  const fs::path grouped = tmp.path / "grouped.db";
  ASSERT_EQ(run_amoeba({"sweep",
                        probe_sweep(tmp.path, "grouped", refined_base(), {0.01}, {0.01},
                                    {{"/species/a/D", {0.07}}})
                            .string(),
                        "--db", grouped.string(), "--quiet"},
                       tmp.path)
                .code,
            0);
  refused(grouped, "1",
          "--probes: probe kC 0.01 k_sigma 0.01 (0.07) has no group of points in the "
          "refined sweep");
  // The lattice comes from the sweep file the database was started from: edited since, it
  // would move, so it is refused (here and by `resume --refine`).
  probe_sweep(tmp.path, "ref", refined_base(), {0.0, 0.03, 0.06}, {-0.02, 0.0, 0.02});
  refused(probes, "1",
          "--db: the sweep file it was started from, " + sweep.string() +
              ", has changed since; refinement needs its axes as they were");
  const auto resumed =
      run_amoeba({"resume", "--db", db.string(), "--quiet", "--refine", "1"}, tmp.path);
  EXPECT_EQ(resumed.code, 2) << resumed.err;
  EXPECT_NE(resumed.err.find("--refine: the sweep file it was started from"), std::string::npos)
      << resumed.err;
}

}  // namespace
