// `amoeba claims`: every kind of test gives the verdict its numbers call for, on databases
// whose rows are known (synthetic) and on a small real sweep; a bad claims file is refused
// by name.
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "sweep/claims/claims.hpp"
#include "sweep/claims/claims_report.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/store/store.hpp"

namespace {

using namespace sweep_test;
namespace sw = amoeba::sweep;

struct Row {
  std::string profile;
  double kC, k_sigma;
  std::string cls, shape = "circular", pattern = "rotation";
  double speed = 0, circle_period = 0;
};

// Row r as the finished, analysed point `id` (with its start as the sweep would store it).
void store_row(sw::Store& store, const std::string& id, const Row& r) {
  const json analysis = {{"classifier_version", "test-1"},
                         {"motility_class", r.cls},
                         {"shape", r.shape},
                         {"margin", 0.5},
                         {"rd_pattern", r.pattern},
                         {"metrics", {{"mean_speed", r.speed}}},
                         {"features", {{"circle_period", r.circle_period}}}};
  auto fields = sw::analysis_fields(analysis);
  const decltype(fields) where = {
      {"state", std::string("finished")}, {"kC", r.kC}, {"k_sigma", r.k_sigma}};
  fields.insert(fields.end(), where.begin(), where.end());
  store.update(id, fields);
  store.db()
      .prepare("UPDATE points SET profile = ?1 WHERE point_id = ?2")
      .bind_all(r.profile, id)
      .run();
}

// A database of the given rows (nothing simulated), one sweep point each; `unfinished` more
// points stay pending. `perturbed` gives every scene seeded noise.
fs::path make_db(const fs::path& dir, const std::string& name, const std::vector<Row>& rows,
                 int unfinished = 0, bool perturbed = false) {
  const fs::path db = dir / (name + ".db");
  sw::Store store(db, sw::Database::Mode::ReadWrite);
  json points_axis = json::array();
  for (std::size_t i = 0; i < rows.size() + static_cast<std::size_t>(unfinished); ++i)
    points_axis.push_back(static_cast<double>(i + 1));
  json base = {{"mechanics", {{"kC", 0}, {"k_sigma", 0}}},
               {"time", {{"end", 10}}},
               {"domain", {{"L", 16.0}}},
               {"initial", {{"profile", "rotation"}}}};
  if (perturbed) base["initial"]["perturbation"] = {{"noise", 0.01}, {"mode", 1}};
  const auto plan =
      sw::parse_plan(json{{"base", base}, {"axes", {{"/time/end", points_axis}}}}, dir, name);
  auto points = plan.points();
  store.add_points(points, dir / (name + ".runs"));
  for (std::size_t i = 0; i < rows.size(); ++i) store_row(store, points[i].id, rows[i]);
  return db;
}

std::vector<sw::ClaimResult> evaluate(const json& claims, const sw::ResultTable& data,
                                      std::vector<sw::Claim>& keep) {
  keep = sw::parse_claims(json{{"source", "test"}, {"claims", claims}}, "claims");
  return sw::evaluate_claims(keep, data);
}

json claim(const std::string& id, const json& where, const json& test,
           const json& partly = json()) {
  json c = {{"id", id}, {"section", "s"}, {"wording", "w"}, {"test", test}};
  if (!where.is_null()) c["where"] = where;
  if (!partly.is_null()) c["partly"] = partly;
  return c;
}

// Rotation start: stationary at kC 0, persistent above, speeds rising with kC; oscillation
// start: stationary everywhere but one alternating runner.
std::vector<Row> diagram() {
  std::vector<Row> rows;
  for (double kC : {0.0, 0.02, 0.04, 0.06})
    for (double ks : {-0.05, 0.0, 0.05}) {
      rows.push_back({"rotation", kC, ks, kC == 0 ? "stationary" : "persistent_runner",
                      kC == 0 ? "circular" : "oval", kC == 0 ? "rotation" : "polarisation",
                      10 * kC - ks});
      rows.push_back({"oscillation", kC, ks,
                      kC == 0.06 && ks == 0 ? "alternating_runner" : "stationary", "egg",
                      "oscillation", kC - 0.1 * ks});
    }
  return rows;
}

TEST(Claims, FractionCountAndPartlyGiveTheVerdictOfTheirNumbers) {
  TempDir tmp;
  const auto data = sw::load_result_table({make_db(tmp.path, "d", diagram())});
  ASSERT_EQ(data.points.size(), 24u);
  std::vector<sw::Claim> keep;
  const auto r = evaluate(
      json::array({
          // 9 of 9 rotation points at kC >= 0.02 persistent.
          claim("all-persistent", {{"profile", {"rotation"}}, {"kC", {0.02, 0.06}}},
                {{"fraction", {{"class", {"persistent_runner"}}}}, {"at_least", 1.0}}),
          // 9 of 12 rotation points persistent: 0.75 fails 0.8 ...
          claim("three-quarters", {{"profile", {"rotation"}}},
                {{"fraction", {{"class", {"persistent_runner"}}}}, {"at_least", 0.8}},
                // ... and holds the weaker 0.75 (inclusive bound).
                {{"fraction", {{"class", {"persistent_runner"}}}}, {"at_least", 0.75}}),
          // Among the oscillation start's stationary cells, all are egg-shaped.
          claim("among", {{"profile", {"oscillation"}}},
                {{"fraction", {{"shape", {"egg"}}}},
                 {"among", {{"class", {"stationary"}}}},
                 {"at_least", 1.0}}),
          // Exactly one alternating runner: count at_least 2 fails, at_most 1 holds.
          claim("two-alternating", json(),
                {{"count", {{"class", {"alternating_runner"}}}}, {"at_least", 2}}),
          claim("at-most-one", json(),
                {{"count", {{"class", {"alternating_runner"}}}}, {"at_most", 1}}),
          // No point in the region: not covered, whatever the test.
          claim("empty-region", {{"kC", {0.5, 0.6}}},
                {{"count", {{"class", {"stationary"}}}}, {"at_least", 0}}),
          // No point of the `among` class: not covered.
          claim("empty-among", json(),
                {{"fraction", {{"shape", {"fan"}}}},
                 {"among", {{"class", {"run_and_turn"}}}},
                 {"at_least", 1.0}}),
          // A weaker form in its own region that fails too: fails.
          claim("weak-fails", {{"profile", {"oscillation"}}},
                {{"count", {{"class", {"persistent_runner"}}}}, {"at_least", 1}},
                {{"where", {{"kC", {0, 0}}}},
                 {"count", {{"class", {"persistent_runner"}}}},
                 {"at_least", 1}}),
          // A number range in the condition: speeds >= 0.3 are the rotation start's kC >= 0.04
          // (6 points) and kC 0.02 at k_sigma -0.05 (0.25 < 0.3: not counted).
          claim("speed-range", {{"profile", {"rotation"}}},
                {{"count", {{"mean_speed", {{"min", 0.3}}}}}, {"at_least", 6}, {"at_most", 6}}),
      }),
      data, keep);
  const auto verdict = [&](const std::string& id) {
    for (const auto& x : r)
      if (x.claim->id == id) return std::string(sw::verdict_name(x.verdict));
    return std::string("missing");
  };
  EXPECT_EQ(verdict("all-persistent"), "holds");
  EXPECT_EQ(verdict("three-quarters"), "partly");
  EXPECT_EQ(verdict("among"), "holds");
  EXPECT_EQ(verdict("two-alternating"), "fails");
  EXPECT_EQ(verdict("at-most-one"), "holds");
  EXPECT_EQ(verdict("empty-region"), "not covered");
  EXPECT_EQ(verdict("empty-among"), "not covered");
  EXPECT_EQ(verdict("weak-fails"), "fails");
  EXPECT_EQ(verdict("speed-range"), "holds");
  EXPECT_NE(r[1].evidence.find("9 of 12 points with class persistent_runner (0.75"),
            std::string::npos)
      << r[1].evidence;
}

TEST(Claims, TrendsAreRankCorrelationsPerGroupAndComparisonsAreRatios) {
  TempDir tmp;
  const auto data = sw::load_result_table({make_db(tmp.path, "d", diagram())});
  std::vector<sw::Claim> keep;
  const auto r = evaluate(
      json::array({
          // Speed rises with kC in every (profile, k_sigma) group: rho = +1 each.
          claim("speed-kc", json(),
                {{"trend",
                  {{"value", "mean_speed"},
                   {"against", "kC"},
                   {"sign", "increasing"},
                   {"per", {"profile", "k_sigma"}}}},
                 {"at_least", 0.99}}),
          // ... so a claim that it falls fails.
          claim("speed-kc-falls", json(),
                {{"trend",
                  {{"value", "mean_speed"},
                   {"against", "kC"},
                   {"sign", "decreasing"},
                   {"per", {"profile", "k_sigma"}}}},
                 {"at_least", 0.5}}),
          // Speed falls with k_sigma in every group.
          claim("speed-ks", json(),
                {{"trend",
                  {{"value", "mean_speed"},
                   {"against", "k_sigma"},
                   {"sign", "decreasing"},
                   {"per", {"profile", "kC"}}}},
                 {"at_least", 0.99}}),
          // Two values of the axis are no trend: not covered.
          claim("two-values", {{"kC", {0, 0.02}}, {"k_sigma", {0, 0}}},
                {{"trend", {{"value", "mean_speed"}, {"against", "kC"}, {"sign", "increasing"}}},
                 {"at_least", 0.5}}),
          // Mean speed of the rotation start over the oscillation start's: (0.3 + ...) known.
          claim("ratio", json(),
                {{"compare",
                  {{"value", "mean_speed"},
                   {"stat", "mean"},
                   {"of", {{"profile", {"rotation"}}}},
                   {"than", {{"profile", {"oscillation"}}}}}},
                 {"at_least", 5.0}}),
      }),
      data, keep);
  EXPECT_EQ(sw::verdict_name(r[0].verdict), std::string("holds")) << r[0].evidence;
  EXPECT_EQ(sw::verdict_name(r[1].verdict), std::string("fails")) << r[1].evidence;
  EXPECT_EQ(sw::verdict_name(r[2].verdict), std::string("holds")) << r[2].evidence;
  EXPECT_EQ(sw::verdict_name(r[3].verdict), std::string("not covered")) << r[3].evidence;
  // Rotation: mean of 10 kC - ks over the grid = 10 * 0.03 = 0.3; oscillation: mean of
  // kC - 0.1 ks = 0.03. Ratio 10.
  EXPECT_NE(r[4].evidence.find("ratio 10 "), std::string::npos) << r[4].evidence;
  EXPECT_EQ(sw::verdict_name(r[4].verdict), std::string("holds"));
}

TEST(Claims, ScenesInTwoDatabasesCountOnceAndUnfinishedPointsNotAtAll) {
  TempDir tmp;
  const auto rows = diagram();
  const fs::path a = make_db(tmp.path, "a", rows, 3);
  // The same plan (name and rows) in a second folder: the same point ids.
  fs::create_directory(tmp.path / "b");
  const fs::path b = make_db(tmp.path / "b", "a", rows);
  const auto data = sw::load_result_table({a, b});
  EXPECT_EQ(data.points.size(), rows.size());
  EXPECT_EQ(data.duplicates, rows.size());
  EXPECT_EQ(data.unfinished, 3u);
  // Perturbed scenes are told apart from unperturbed ones.
  const fs::path c =
      make_db(tmp.path, "c", {{"oscillation", 0.04, 0, "persistent_runner"}}, 0, true);
  const auto with_c = sw::load_result_table({a, c});
  std::vector<sw::Claim> keep;
  const auto r = evaluate(
      json::array(
          {claim("perturbed", {{"perturbed", true}},
                 {{"count", {{"class", {"persistent_runner"}}}}, {"at_least", 1}, {"at_most", 1}}),
           claim("unperturbed", {{"perturbed", false}, {"profile", {"oscillation"}}},
                 {{"count", {{"class", {"persistent_runner"}}}}, {"at_most", 0}})}),
      with_c, keep);
  EXPECT_EQ(sw::verdict_name(r[0].verdict), std::string("holds")) << r[0].evidence;
  EXPECT_EQ(r[0].points, 1u);
  EXPECT_EQ(sw::verdict_name(r[1].verdict), std::string("holds")) << r[1].evidence;
  EXPECT_EQ(r[1].points, 12u);
}

// A run the model stopped (negative tension) is kept by the sweep as a failed point with
// sim_status ill_posed: it is an outcome, counted with class ill_posed; a crash is not.
TEST(Claims, AnIllPosedRunCountsAsIllPosedAndACrashNotAtAll) {
  TempDir tmp;
  const fs::path db = make_db(tmp.path, "d", {{"rotation", 0.02, -0.05, "stationary"}}, 2);
  {
    sw::Store store(db, sw::Database::Mode::ReadWrite);
    auto pending =
        store.db().prepare("SELECT point_id FROM points WHERE state = 'pending' ORDER BY ordinal");
    std::vector<std::string> ids;
    while (pending.step()) ids.push_back(pending.text(0));
    ASSERT_EQ(ids.size(), 2u);
    store.db()
        .prepare(
            "UPDATE points SET state = 'failed', sim_status = 'ill_posed', "
            "profile = 'rotation', kC = 0.06, k_sigma = -0.05 WHERE point_id = ?1")
        .bind_all(ids[0])
        .run();
    store.db()
        .prepare(
            "UPDATE points SET state = 'failed', sim_status = 'crashed' "
            "WHERE point_id = ?1")
        .bind_all(ids[1])
        .run();
  }
  const auto data = sw::load_result_table({db});
  ASSERT_EQ(data.points.size(), 2u);
  EXPECT_EQ(data.unfinished, 1u);
  EXPECT_EQ(data.points[1].motility_class, "ill_posed");
  EXPECT_EQ(data.points[1].kC, 0.06);
}

TEST(Claims, ThePapersClaimsParseWithDistinctIdsAndWordsOfTheirOwn) {
  const auto claims = sw::parse_claims(json::parse(sw::paper_claims_text()), "paper-claims");
  EXPECT_GE(claims.size(), 30u);
  for (const auto& c : claims) {
    EXPECT_GT(c.wording.size(), 30u) << c.id;
    EXPECT_FALSE(c.section.empty()) << c.id;
  }
}

TEST(Claims, ABadClaimsFileIsRefusedByKeyAndRule) {
  TempDir tmp;
  const fs::path db = make_db(tmp.path, "d", diagram());
  const auto refused = [&](const json& claims, const std::string& message) {
    write_text(tmp.path / "c.json", json{{"source", "t"}, {"claims", claims}}.dump());
    expect_refused({"claims", "--db", db.string(), "--claims", (tmp.path / "c.json").string()},
                   tmp.path, message);
  };
  const json ok_test = {{"count", {{"class", {"stationary"}}}}, {"at_least", 1}};
  refused(json::array({claim("a", json(), {{"count", {{"class", {"walking"}}}}, {"at_least", 1}})}),
          "claims.claims[0].test.count.class: 'walking' is not one of stationary");
  refused(json::array({claim("a", json(), {{"fraction", json::object()}, {"at_least", 1.5}})}),
          "claims.claims[0].test.at_least: a fraction lies in [0, 1], got 1.5");
  refused(
      json::array({claim("a", json(),
                         {{"count", json::object()}, {"trend", json::object()}, {"at_least", 1}})}),
      "claims.claims[0].test: needs exactly one of fraction, count, trend, compare");
  refused(json::array({claim("a", json(), ok_test), claim("a", json(), ok_test)}),
          "claims.claims[1].id: 'a' is used twice");
  refused(json::array({claim("a", {{"kC", {0.06, 0.0}}}, ok_test)}),
          "claims.claims[0].where.kC: must be [low, high] with low <= high");
  refused(
      json::array({claim("a", json(), {{"count", {{"speed", {{"min", 1}}}}}, {"at_least", 1}})}),
      "claims.claims[0].test.count.speed: is neither a label");
  refused(json::array({claim("a", {{"colour", "red"}}, ok_test)}), "claims.claims[0].where");
  refused(json::array({claim("a", json(), {{"count", json::object()}})}),
          "claims.claims[0].test.at_least: a test needs at_least, at_most or both");
  write_text(tmp.path / "c.json", "{\"source\": \"t\", \"claims\": [");
  expect_refused({"claims", "--db", db.string(), "--claims", (tmp.path / "c.json").string()},
                 tmp.path, "not valid JSON");
  expect_refused({"claims", "--db", (tmp.path / "none.db").string()}, tmp.path,
                 "--db: no database");
  expect_refused({"claims", "--db", db.string(), "--only", "no-such-claim"}, tmp.path,
                 "--only: no claim 'no-such-claim'");
}

// The committed form of a database: the same points, numbers and verdicts as the database.
TEST(Claims, AnExportedTableGivesTheVerdictsOfItsDatabase) {
  TempDir tmp;
  const fs::path db = make_db(tmp.path, "d", diagram(), 2);
  const fs::path table = tmp.path / "d.json";
  const auto e = run_amoeba({"export", "--db", db.string(), "-o", table.string()}, tmp.path);
  ASSERT_EQ(e.code, 0) << e.err;
  const auto from_db = sw::load_result_table({db}), from_table = sw::load_result_table({table});
  ASSERT_EQ(from_table.points.size(), from_db.points.size());
  EXPECT_EQ(from_table.unfinished, 0u);  // the table holds finished points only
  for (std::size_t i = 0; i < from_db.points.size(); ++i) {
    const auto &a = from_db.points[i], &b = from_table.points[i];
    EXPECT_EQ(a.point_id, b.point_id);
    EXPECT_EQ(a.motility_class, b.motility_class);
    EXPECT_EQ(a.profile, b.profile);
    EXPECT_EQ(a.number("mean_speed"), b.number("mean_speed"));
    EXPECT_EQ(a.number("features.circle_period"), b.number("features.circle_period"));
    EXPECT_EQ(a.kC, b.kC);
  }
  const auto text = [&](const fs::path& source) {
    return run_amoeba({"claims", "--db", source.string(), "--format", "markdown"}, tmp.path);
  };
  const auto a = text(db), b = text(table);
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  // Identical but for the source's name in the headline.
  const auto body = [](const std::string& s) { return s.substr(s.find("\n")); };
  EXPECT_EQ(body(a.out), body(b.out));
  // A JSON file that is not a table is refused by name.
  write_text(tmp.path / "other.json", "{\"claims\": []}");
  expect_refused({"claims", "--db", (tmp.path / "other.json").string()}, tmp.path,
                 "neither a sweep database nor a result table");
}

// A stretched diagram: kC bounds (of regions and of conditions) times the kC scale, k_sigma
// bounds times theirs; the database is judged as the paper's diagram at those couplings.
TEST(Claims, AStretchedDiagramScalesEveryBoundOfItsAxes) {
  TempDir tmp;
  const fs::path db = make_db(tmp.path, "d", diagram());
  const auto data = sw::load_result_table({db});
  const json claims = json::array({
      // kC 0.02..0.03 holds 3 rotation runners; stretched x2, kC 0.04..0.06 holds 6.
      claim("runners", {{"profile", {"rotation"}}, {"kC", {0.02, 0.03}}},
            {{"count", {{"class", {"persistent_runner"}}}}, {"at_least", 6}}),
      // k_sigma -0.025..0.025 is the three k_sigma = 0 points; x2 takes in -0.05 and 0.05.
      claim("width", {{"profile", {"rotation"}}, {"kC", {0, 0}}},
            {{"count", {{"k_sigma", {{"min", -0.025}, {"max", 0.025}}}}}, {"at_least", 3}}),
  });
  std::vector<sw::Claim> plain, stretched;
  const auto r1 = evaluate(claims, data, plain);
  EXPECT_EQ(r1[0].verdict, sw::Verdict::fails) << r1[0].evidence;
  EXPECT_EQ(r1[1].verdict, sw::Verdict::fails) << r1[1].evidence;
  stretched = sw::parse_claims(json{{"source", "t"}, {"claims", claims}}, "claims");
  sw::scale_diagram(stretched, 2.0, 2.0);
  const auto r2 = sw::evaluate_claims(stretched, data);
  EXPECT_EQ(r2[0].verdict, sw::Verdict::holds) << r2[0].evidence;
  EXPECT_EQ(r2[1].verdict, sw::Verdict::holds) << r2[1].evidence;
  EXPECT_EQ(r2[0].claim->region.describe(), "rotation start, kC 0.04 to 0.06");
  EXPECT_THROW(sw::scale_diagram(stretched, 0.0, 1.0), amoeba::InputError);
  // The command: the same verdicts; a scale that is not > 0 is refused before anything.
  write_text(tmp.path / "c.json", json{{"source", "t"}, {"claims", claims}}.dump());
  const auto r =
      run_amoeba({"claims", "--db", db.string(), "--claims", (tmp.path / "c.json").string(),
                  "--kC-scale", "2", "--k-sigma-scale", "2", "--format", "json"},
                 tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["claims"][0]["verdict"], "holds");
  EXPECT_EQ(json::parse(r.out)["claims"][1]["verdict"], "holds");
  EXPECT_EQ(run_amoeba({"claims", "--db", db.string(), "--kC-scale", "0"}, tmp.path).code, 2);
}

// The claims' diagram bounds every claim that has no kC (k_sigma) bound of its own: points of a
// sweep beyond it are not the paper's diagram, until the diagram is stretched to take them in.
TEST(Claims, AClaimWithoutBoundsAppliesInsideTheDiagramStretchedWithIt) {
  TempDir tmp;
  std::vector<Row> rows = diagram();
  rows.push_back({"rotation", 0.12, 0.0, "run_and_turn"});  // beyond kC 0.06
  const fs::path db = make_db(tmp.path, "d", rows);
  const auto data = sw::load_result_table({db});
  const json claims = json::array({
      claim("anywhere", json(), {{"count", {{"class", {"run_and_turn"}}}}, {"at_least", 1}}),
      // Its own kC bound wins over the diagram's.
      claim("own", {{"kC", {0.1, 0.2}}},
            {{"count", {{"class", {"run_and_turn"}}}}, {"at_least", 1}}),
  });
  const json doc = {{"source", "t"},
                    {"diagram", {{"kC", {0, 0.06}}, {"k_sigma", {-0.05, 0.05}}}},
                    {"claims", claims}};
  auto bounded = sw::parse_claims(doc, "claims");
  EXPECT_EQ(bounded[0].region.describe(), "kC 0 to 0.06, k_sigma -0.05 to 0.05");
  auto r = sw::evaluate_claims(bounded, data);
  EXPECT_EQ(r[0].verdict, sw::Verdict::fails) << r[0].evidence;
  EXPECT_EQ(r[0].points, diagram().size());
  EXPECT_EQ(r[1].verdict, sw::Verdict::holds) << r[1].evidence;
  sw::scale_diagram(bounded, 2.0, 1.0);  // the diagram now ends at kC 0.12
  r = sw::evaluate_claims(bounded, data);
  EXPECT_EQ(r[0].verdict, sw::Verdict::holds) << r[0].evidence;
  // Without a diagram (a claims file of one's own) such a claim is about every point.
  std::vector<sw::Claim> open;
  EXPECT_EQ(evaluate(claims, data, open)[0].verdict, sw::Verdict::holds);
  // A diagram must give both axes as [low, high].
  json bad = doc;
  bad["diagram"].erase("k_sigma");
  EXPECT_THROW(sw::parse_claims(bad, "claims"), amoeba::InputError);
  bad = doc;
  bad["diagram"]["L"] = {16, 32};
  EXPECT_THROW(sw::parse_claims(bad, "claims"), amoeba::InputError);
}

// A search's database: each parameter set (a case) with its rows; the kC axis only makes the
// points distinct (the rows then set kC and k_sigma), so the cases alone tell sets apart.
fs::path make_sets_db(const fs::path& dir,
                      const std::vector<std::pair<json, std::vector<Row>>>& sets) {
  const fs::path db = dir / "search.db";
  sw::Store store(db, sw::Database::Mode::ReadWrite);
  json cases = json::array(), kc_axis = json::array();
  for (const auto& set : sets) cases.push_back(set.first);
  for (std::size_t i = 0; i < sets.front().second.size(); ++i)
    kc_axis.push_back(static_cast<double>(i + 1));
  const json base = {{"mechanics", {{"kC", 0}, {"k_sigma", 0}, {"nu", 1.0}}},
                     {"time", {{"end", 10}}},
                     {"domain", {{"L", 16.0}}},
                     {"initial", {{"profile", "rotation"}}}};
  const auto plan = sw::parse_plan(
      json{{"base", base}, {"cases", cases}, {"axes", {{"kC", kc_axis}}}}, dir, "search");
  const auto points = plan.points();
  store.add_points(points, dir / "search.runs");
  std::size_t at = 0;
  for (const auto& set : sets)
    for (const Row& r : set.second) store_row(store, points[at++].id, r);
  return db;
}

// `--per-set`: each parameter set of a search is scored on its own points, best first, from
// the database and from its exported table alike.
TEST(Claims, EachParameterSetOfASearchIsScoredOnItsOwnPoints) {
  TempDir tmp;
  std::vector<Row> runners, resting;
  for (double kC : {0.0, 0.02, 0.04, 0.06}) {
    runners.push_back({"rotation", kC, 0.0, kC == 0 ? "stationary" : "persistent_runner"});
    resting.push_back({"rotation", kC, 0.0, "stationary"});
  }
  // The resting set first in the file: the ranking, not the order, puts the runners first.
  const fs::path db =
      make_sets_db(tmp.path, {{json::object(), resting}, {{{"/mechanics/nu", 2.0}}, runners}});
  const auto data = sw::load_result_table({db});
  ASSERT_EQ(data.points.size(), 8u);
  const json doc = {
      {"source", "t"},
      {"claims",
       json::array({claim("runners", {{"kC", {0.02, 0.06}}},
                          {{"fraction", {{"class", {"persistent_runner"}}}}, {"at_least", 1.0}}),
                    claim("rest-at-zero", {{"kC", {0, 0}}},
                          {{"fraction", {{"class", {"stationary"}}}}, {"at_least", 1.0}})})}};
  const std::vector<sw::Claim> claims = sw::parse_claims(doc, "claims");
  const auto sets = sw::score_parameter_sets(claims, data);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].parameters, (json{{"/mechanics/nu", 2.0}}));
  EXPECT_EQ(sets[0].data.points.size(), 4u);
  EXPECT_EQ(sets[0].count(sw::Verdict::holds), 2);
  EXPECT_EQ(sets[1].parameters, json::object());
  EXPECT_EQ(sets[1].count(sw::Verdict::holds), 1);
  EXPECT_EQ(sets[1].count(sw::Verdict::fails), 1);
  // The whole database at once mixes them: the runner claim fails (3 of 6).
  EXPECT_EQ(sw::evaluate_claims(claims, data)[0].verdict, sw::Verdict::fails);
  // The command, from the database and from its exported table.
  const fs::path table = tmp.path / "search.json";
  ASSERT_EQ(run_amoeba({"export", "--db", db.string(), "-o", table.string()}, tmp.path).code, 0);
  for (const fs::path& source : {db, table}) {
    const auto r =
        run_amoeba({"claims", "--db", source.string(), "--per-set", "--format", "json"}, tmp.path);
    ASSERT_EQ(r.code, 0) << r.err;
    const json out = json::parse(r.out);
    ASSERT_EQ(out["sets"].size(), 2u);
    EXPECT_EQ(out["sets"][0]["parameters"], (json{{"/mechanics/nu", 2.0}})) << source;
    EXPECT_EQ(out["sets"][1]["parameters"], json::object()) << source;
    EXPECT_EQ(out["sets"][1]["points"], 4);
  }
  write_text(tmp.path / "c.json", doc.dump());
  const auto md = run_amoeba({"claims", "--db", table.string(), "--claims",
                              (tmp.path / "c.json").string(), "--per-set", "--format", "markdown"},
                             tmp.path);
  ASSERT_EQ(md.code, 0) << md.err;
  EXPECT_NE(md.out.find("| 1 | mechanics/nu = 2.0 | 4 |"), std::string::npos) << md.out;
  EXPECT_NE(md.out.find("the base set"), std::string::npos) << md.out;
  // rest-at-zero holds for both sets: said once, not per set.
  EXPECT_NE(md.out.find("Every set holds 1: `rest-at-zero`."), std::string::npos) << md.out;
  EXPECT_NE(md.out.find("| 0 | 0 | `runners` |"), std::string::npos) << md.out;
}

// A real sweep (four points of the frozen-cell reaction-diffusion scene, simulated and
// analysed): the command's count of RD patterns is the one the database holds, for the
// text, Markdown and JSON forms alike.
TEST(Claims, ASmallRealSweepIsEvaluated) {
  TempDir tmp;
  const fs::path sweep = write_sweep(tmp.path, 40, kFourPoints, {{"timeout_s", 120}});
  const fs::path db = tmp.path / "real.db";
  const auto run = run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path);
  ASSERT_EQ(run.code, 0) << run.err;
  std::map<std::string, int> patterns;
  for (const auto& [id, a] : results(db)) ++patterns[a.value("rd_pattern", std::string())];
  ASSERT_EQ(patterns.size() >= 1, true);
  const auto& [pattern, n] = *patterns.begin();
  write_text(
      tmp.path / "c.json",
      json{{"source", "t"},
           {"claims",
            json::array(
                {claim("pattern", json(),
                       {{"count", {{"rd_pattern", {pattern}}}}, {"at_least", n}, {"at_most", n}}),
                 claim("more", json(),
                       {{"count", {{"rd_pattern", {pattern}}}}, {"at_least", n + 1}}),
                 claim("paper-region", {{"kC", {0.05, 0.06}}},
                       {{"count", json::object()}, {"at_least", 0}})})}}
          .dump());
  const auto out = run_amoeba({"claims", "--db", db.string(), "--claims",
                               (tmp.path / "c.json").string(), "--format", "json"},
                              tmp.path);
  ASSERT_EQ(out.code, 0) << out.err;
  const json doc = json::parse(out.out);
  EXPECT_EQ(doc["points"], 4);
  EXPECT_EQ(doc["claims"][0]["verdict"], "holds") << doc.dump(1);
  EXPECT_EQ(doc["claims"][1]["verdict"], "fails") << doc.dump(1);
  // kC of this scene is 0 (no flow): the region of the paper's corner holds none of it.
  EXPECT_EQ(doc["claims"][2]["verdict"], "not covered") << doc.dump(1);
  EXPECT_EQ(doc["summary"], "3 claims: 1 hold, 0 partly, 1 fail, 1 not covered");
  const auto md = run_amoeba({"claims", "--db", db.string(), "--claims",
                              (tmp.path / "c.json").string(), "--format", "markdown"},
                             tmp.path);
  ASSERT_EQ(md.code, 0) << md.err;
  EXPECT_NE(md.out.find("| `pattern` | w | every point | "), std::string::npos) << md.out;
  // The paper's own claims run on it too: every claim gets a verdict.
  const auto paper = run_amoeba({"claims", "--db", db.string(), "--format", "json"}, tmp.path);
  ASSERT_EQ(paper.code, 0) << paper.err;
  EXPECT_EQ(json::parse(paper.out)["claims"].size(),
            sw::parse_claims(json::parse(sw::paper_claims_text()), "p").size());
}

}  // namespace
