// The README's way in from Python: sweep/examples/explore.py (sqlite3 + pandas, h5py) on a
// small real sweep, checked against the database and the run file it opens, the README's own
// snippet run on the same database, and a database moved with its runs folder still opened.
#include <gtest/gtest.h>

#include <regex>

#include "helpers.hpp"
#include "io/h5.hpp"

namespace sweep_test {
namespace {

// Runs the example (or another script) with Debian's python3 to completion.
Result explore(const std::vector<std::string>& args, const fs::path& scratch,
               const fs::path& script = fs::path(AMOEBA_SOURCE_DIR) / "sweep/examples/explore.py") {
  std::vector<std::string> argv = {"/usr/bin/python3", script.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_program(argv, scratch, 120);
}

TEST(ExploreExample, PrintsThePointsAndOpensTheFastestRun) {
  ASSERT_EQ(std::system("/usr/bin/python3 -c 'import pandas, h5py' 2>/dev/null"), 0)
      << "python3-pandas or python3-h5py is not installed (setup.sh installs them)";
  TempDir tmp;
  const fs::path db = motile_sweep(tmp.path, "explore");
  const Result r = explore({"--db", db.string()}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("2 points, 2 finished\n"), std::string::npos) << r.out;
  // The fastest point, as the database says.
  const auto t = [&] {
    amoeba::sweep::Store store(db, amoeba::sweep::Database::Mode::ReadOnly);
    return amoeba::sweep::select_points(
        store.db(), {"point_id", "kC", "motility_class", "mean_speed", "run_dir"}, {});
  }();
  ASSERT_EQ(t.rows.size(), 2u);
  const auto speed = [](const auto& row) { return std::get<double>(row[3]); };
  const auto& fast = speed(t.rows[0]) >= speed(t.rows[1]) ? t.rows[0] : t.rows[1];
  const std::string id = std::get<std::string>(fast[0]);
  const std::string cls = std::get<std::string>(fast[2]);
  EXPECT_NE(r.out.find("point " + id + ": kC = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(", " + cls + "\n"), std::string::npos) << r.out;
  // Per profile and class, the points it holds.
  EXPECT_NE(r.out.find("\nrotation "), std::string::npos) << r.out;
  for (const auto& row : t.rows)
    EXPECT_TRUE(std::regex_search(r.out, std::regex(std::get<std::string>(row[2]) + " +[12]\n")))
        << r.out;
  // What the run file holds: 11 snapshots to 20 s, the cell's area, the flow.
  EXPECT_NE(r.out.find("run run.h5: status finished, 11 snapshots to t = 20 s, grid 32 x 32, "
                       "scene end 20 s"),
            std::string::npos)
      << r.out;
  auto f =
      amoeba::h5::open_file(std::get<std::string>(fast[4]) + "/run.h5", amoeba::h5::Mode::read);
  const auto phi = amoeba::h5::read_all(f.get(), "/snapshots/phi");
  double area = 0;
  for (std::size_t i = phi.size() - 32 * 32; i < phi.size(); ++i) area += phi[i] * 0.5 * 0.5;
  char expected[64];
  std::snprintf(expected, sizeof expected, "cell area %.4g um^2, centre moved ", area);
  EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  EXPECT_NE(r.out.find("largest flow speed at the end "), std::string::npos) << r.out;

  // The README's snippet runs as it is, on this database.
  const std::string readme = read_text(fs::path(AMOEBA_SOURCE_DIR) / "README.md");
  const auto from = readme.find("```python\n", readme.find("## From Python"));
  ASSERT_NE(from, std::string::npos);
  std::string snippet = readme.substr(from + 10, readme.find("```", from + 10) - from - 10);
  const std::string shipped = "results/default.db";
  ASSERT_NE(snippet.find(shipped), std::string::npos);
  snippet.replace(snippet.find(shipped), shipped.size(), db.string());
  write_text(tmp.path / "snippet.py", snippet + "print(len(points), phi.shape, h)\n");
  const Result py = explore({}, tmp.path, tmp.path / "snippet.py");
  ASSERT_EQ(py.code, 0) << py.err;
  EXPECT_EQ(py.out, "2 (32, 32) 0.5\n");

  // Moved elsewhere with its runs folder (run_dir no longer exists): the run is found beside.
  const fs::path moved = tmp.path / "moved";
  fs::create_directories(moved);
  fs::rename(db, moved / "explore.db");
  fs::rename(tmp.path / "explore.runs", moved / "explore.runs");
  const Result m = explore({"--db", (moved / "explore.db").string(), "--point", id}, tmp.path);
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.out.find("point " + id + ": "), std::string::npos) << m.out;
  EXPECT_NE(m.out.find(expected), std::string::npos) << m.out;
  const Result bad =
      explore({"--db", (moved / "explore.db").string(), "--point", "nope"}, tmp.path);
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("no point nope in "), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace sweep_test
