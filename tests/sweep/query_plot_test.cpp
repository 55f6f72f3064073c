// Reading a database: filters are data, never SQL; the phase-diagram plot from synthetic rows.
#include <gtest/gtest.h>

#include <sstream>

#include "helpers.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/store.hpp"

namespace {

using namespace sweep_test;
namespace sw = amoeba::sweep;

const char* const kClasses[] = {"stationary", "persistent_runner", "alternating_runner",
                                "circular_runner", "run_and_turn"};
const char* const kShapes[] = {"circular", "oval",     "egg",       "stadium",
                               "fan",      "dumbbell", "keratocyte"};

// A 2 profiles x 4 kC x 5 k_sigma database whose finished rows cycle through every class and
// shape, plus one failed point; rows are written directly, nothing is simulated.
fs::path synthetic_db(const fs::path& dir) {
  const fs::path db = dir / "synthetic.db";
  sw::Store store(db, sw::Database::Mode::ReadWrite);
  const auto plan = sw::parse_plan(json::parse(R"({
      "base": {"mechanics": {"kC": 0, "k_sigma": 0}, "time": {"end": 10}},
      "axes": {"profile": ["rotation", "oscillation"], "kC": {"range": [0, 0.06, 4]},
               "k_sigma": {"range": [-0.05, 0.05, 5]}}})"),
                                   dir, "synthetic");
  const auto points = plan.points();
  store.add_points(points, dir / "synthetic.runs");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 7) {
      store.update(points[i].id, sw::PointState::Failed,
                   {{"reason", "crashed: signal 11 (SIGSEGV)"}});
      continue;
    }
    // Point 9: no rule held; stored as undetermined with its nearest class.
    const bool undetermined = i == 9;
    json analysis = {{"classifier_version", "test-1"},
                     {"motility_class", undetermined ? "undetermined" : kClasses[i % 5]},
                     {"nearest_class", kClasses[i % 5]},
                     {"shape", kShapes[i % 7]},
                     {"margin", undetermined ? -0.2 : 0.5},
                     {"rd_pattern", "rotation"},
                     {"rd_period", 100.0},
                     {"metrics", {{"mean_speed", 0.01 * static_cast<double>(i)}}}};
    auto fields = sw::analysis_fields(analysis);
    fields.push_back({"state", "finished"});
    store.update(points[i].id, fields);
  }
  return db;
}

TEST(Query, FiltersWithQuotesAndSqlMetacharactersAreData) {
  TempDir tmp;
  const fs::path db = synthetic_db(tmp.path);
  const std::string evil = "x' OR '1'='1\"; DROP TABLE points; --";
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    const auto rows =
        store.rows_in({sw::PointState::Pending, sw::PointState::Finished, sw::PointState::Failed});
    ASSERT_FALSE(rows.empty());
    store.update(rows[3].id, {{"reason", evil}});
  }
  sw::Store reader(db, sw::Database::Mode::ReadOnly);
  // The injection attempt matches exactly the one row holding that text, and drops nothing.
  const auto hit = sw::select_points(reader.db(), {"point_id", "reason"}, {{"reason", evil}});
  ASSERT_EQ(hit.rows.size(), 1u);
  EXPECT_EQ(std::get<std::string>(hit.rows[0][1]), evil);
  for (const std::string v : {"' OR 1=1 --", "%", "*", "1 OR 1", "rotation' --"}) {
    const auto none = sw::select_points(reader.db(), {"point_id"}, {{"profile", v}});
    EXPECT_TRUE(none.rows.empty()) << v;
  }
  EXPECT_EQ(sw::select_points(reader.db(), {"point_id"}, {}).rows.size(), 40u);
  // Numbers compare as numbers; several filters must all hold.
  EXPECT_EQ(sw::select_points(reader.db(), {"point_id"}, {{"kC", "0.02"}}).rows.size(), 10u);
  EXPECT_EQ(sw::select_points(reader.db(), {"point_id"}, {{"kC", "0.02"}, {"profile", "rotation"}})
                .rows.size(),
            5u);
  // Column names are checked against the whitelist, both in filters and in the column list.
  EXPECT_THROW(sw::parse_filter("reason = '' OR 1=1 --=x"), amoeba::InputError);
  EXPECT_THROW(sw::parse_filter("noequals"), amoeba::InputError);
  EXPECT_THROW(sw::select_points(reader.db(), {"point_id; DROP TABLE points"}, {}),
               amoeba::InputError);

  // The command line goes the same way: quotes survive into csv and json untouched.
  const auto csv = run_amoeba({"query", "--db", db.string(), "--where", "reason=" + evil,
                               "--columns", "point_id,reason", "--format", "csv"},
                              tmp.path);
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_NE(csv.out.find("\"x' OR '1'='1\"\"; DROP TABLE points; --\""), std::string::npos)
      << csv.out;
  const auto js = run_amoeba(
      {"query", "--db", db.string(), "--where", "reason=" + evil, "--format", "json"}, tmp.path);
  ASSERT_EQ(js.code, 0) << js.err;
  const auto rows = json::parse(js.out);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0]["reason"], evil);
  const auto bad = run_amoeba({"query", "--db", db.string(), "--where", "1=1"}, tmp.path);
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err.rfind("query.where: unknown column '1'", 0), 0u) << bad.err;
  EXPECT_EQ(sw::select_points(reader.db(), {"point_id"}, {}).rows.size(), 40u);
}

TEST(Query, CsvQuotesFieldsThatNeedIt) {
  sw::Table t{{"a", "b"},
              {{std::string("plain"), std::string("has, comma \"q\"")}, {std::int64_t{3}, 0.5}}};
  std::ostringstream out;
  sw::write_csv(out, t);
  EXPECT_EQ(out.str(), "a,b\nplain,\"has, comma \"\"q\"\"\"\n3,0.5\n");
}

// A 3 x 3 grid, stationary at kC = 0 and persistent above: the estimated border is the three
// segments across the columns, the outer two cut at the grid's edge (a bisector of the outer
// pairs would reach half a spacing beyond it). With the centre point not finished (as while a
// refinement runs) only the two outer columns keep theirs: an unfinished point is neither a side of
// a border nor does it join its neighbours across itself.
TEST(Plot, EstimatedBordersLieBetweenOutcomesOnly) {
  TempDir tmp;
  const fs::path db = tmp.path / "borders.db";
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    const auto plan = sw::parse_plan(json::parse(R"({
        "base": {"mechanics": {"kC": 0, "k_sigma": 0}, "time": {"end": 10}},
        "axes": {"kC": {"range": [0, 0.06, 3]}, "k_sigma": {"range": [-0.05, 0.05, 3]}}})"),
                                     tmp.path, "borders");
    const auto points = plan.points();
    store.add_points(points, tmp.path / "borders.runs");
    for (const auto& p : points) {
      auto fields = sw::analysis_fields(
          {{"classifier_version", "test-1"},
           {"motility_class", p.axes["/mechanics/kC"] == 0 ? "stationary" : "persistent_runner"},
           {"margin", 0.5}});
      fields.push_back({"state", "finished"});
      store.update(p.id, fields);
    }
  }
  json drawn;
  const auto segments = [&] {
    const auto r = run_amoeba(
        {"plot", "phase-diagram", "--db", db.string(), "-o", (tmp.path / "b.png").string()},
        tmp.path);
    EXPECT_EQ(r.code, 0) << r.err;
    drawn = json::parse(r.out);
    return drawn["border_segments"].begin().value().get<int>();
  };
  EXPECT_EQ(segments(), 3);
  for (const char* key :
       {"grid_extent", "border_extent", "title", "axes_labelled", "text_overlaps"})
    ASSERT_TRUE(drawn.contains(key)) << key << " missing: " << drawn;
  const json grid = drawn["grid_extent"].begin().value(),
             border = drawn["border_extent"].begin().value();
  const double want_grid[] = {-0.05, 0.05, 0.0, 0.06};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(grid[k].get<double>(), want_grid[k], 1e-12) << drawn;
  // Across the whole width, at kC = 0.015 (between the first two rows), and no further.
  EXPECT_NEAR(border[0].get<double>(), -0.05, 1e-12) << drawn;
  EXPECT_NEAR(border[1].get<double>(), 0.05, 1e-12) << drawn;
  EXPECT_NEAR(border[2].get<double>(), 0.015, 1e-12) << drawn;
  EXPECT_NEAR(border[3].get<double>(), 0.015, 1e-12) << drawn;
  // No sweep file was recorded: the title names the database, and the scenes' own tolerances.
  EXPECT_EQ(drawn["title"], "phase diagram: sweep borders, the scenes' own tolerances (no preset)");
  EXPECT_EQ(drawn["axes_labelled"], true) << drawn["unlabelled_axes"];
  EXPECT_EQ(drawn["text_overlaps"], 0) << drawn["overlapping_texts"];
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    store.db().exec(
        "UPDATE points SET state = 'pending', motility_class = NULL "
        "WHERE kC = 0.03 AND k_sigma = 0");
  }
  EXPECT_EQ(segments(), 2);
}

TEST(Plot, PhaseDiagramFromADatabaseHoldingEveryClass) {
  TempDir tmp;
  const fs::path db = synthetic_db(tmp.path);
  {
    sw::Store reader(db, sw::Database::Mode::ReadOnly);
    for (const char* c : kClasses)
      EXPECT_FALSE(
          sw::select_points(reader.db(), {"point_id"}, {{"motility_class", c}}).rows.empty())
          << c;
  }
  {
    sw::Store reader(db, sw::Database::Mode::ReadOnly);
    const auto u = sw::select_points(reader.db(), {"point_id", "margin"},
                                     {{"motility_class", "undetermined"}});
    ASSERT_EQ(u.rows.size(), 1u);
    EXPECT_DOUBLE_EQ(std::get<double>(u.rows[0][1]), -0.2);
  }
  const auto q = run_amoeba(
      {"query", "--db", db.string(), "--where", "motility_class=undetermined"}, tmp.path);
  ASSERT_EQ(q.code, 0) << q.err;
  EXPECT_NE(q.out.find("undetermined"), std::string::npos) << q.out;
  const fs::path png = tmp.path / "pd.png";
  const auto r = run_amoeba(
      {"plot", "phase-diagram", "--db", db.string(), "-o", png.string(), "--title", "synthetic"},
      tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  // The legend counts every class, the undetermined point among them.
  const json drawn = json::parse(r.out);
  const json legend = drawn["legend"];
  for (const char* key :
       {"grid_extent", "border_extent", "title", "axes_labelled", "text_overlaps"})
    ASSERT_TRUE(drawn.contains(key)) << key << " missing: " << r.out;
  EXPECT_EQ(drawn["title"], "synthetic\nsweep synthetic, the scenes' own tolerances (no preset)");
  EXPECT_EQ(drawn["axes_labelled"], true) << drawn["unlabelled_axes"];
  EXPECT_EQ(drawn["text_overlaps"], 0) << drawn["overlapping_texts"];
  for (const auto& [profile, border] : drawn["border_extent"].items()) {
    const json& grid = drawn["grid_extent"][profile];
    EXPECT_GE(border[0].get<double>(), grid[0].get<double>() - 1e-12) << profile;
    EXPECT_LE(border[1].get<double>(), grid[1].get<double>() + 1e-12) << profile;
    EXPECT_GE(border[2].get<double>(), grid[2].get<double>() - 1e-12) << profile;
    EXPECT_LE(border[3].get<double>(), grid[3].get<double>() + 1e-12) << profile;
  }
  EXPECT_NE(std::find(legend.begin(), legend.end(), "undetermined (1)"), legend.end()) << r.out;
  EXPECT_NE(std::find(legend.begin(), legend.end(), "failed (1)"), legend.end()) << r.out;
  ASSERT_TRUE(fs::exists(png));
  const std::string bytes = read_text(png);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  // Two panels, a legend and 40 markers: far above an empty figure's size.
  EXPECT_GT(fs::file_size(png), 30000u);
  if (const char* keep = std::getenv("AMOEBA_KEEP_PLOT"))
    fs::copy_file(png, keep, fs::copy_options::overwrite_existing);

  const auto wrong =
      run_amoeba({"plot", "histogram", "--db", db.string(), "-o", png.string()}, tmp.path);
  EXPECT_EQ(wrong.code, 2);
}

}  // namespace
