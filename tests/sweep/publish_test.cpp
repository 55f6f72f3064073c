// `amoeba publish`: marked parts of the documents are remade from the result tables, --check
// finds a part that differs, and a bad marker is refused by document and line. The repository's
// own documents are checked by the test publish.repository (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include "helpers.hpp"
#include "input/format.hpp"
#include "input/input_error.hpp"
#include "sweep/publish/generators.hpp"
#include "sweep/publish/publish.hpp"

namespace {

using namespace sweep_test;
namespace sw = amoeba::sweep;

// A result table of four points: a box ladder of one runner whose speed falls towards 0.3
// as 0.3 + 10.24 / L^2, and one stationary cell that is stationary in every box.
void write_table(const fs::path& root) {
  fs::create_directories(root / "results" / "data");
  json pts = json::array();
  int i = 0;
  for (double L : {16.0, 24.0, 32.0, 64.0}) {
    const double v = 0.3 + 10.24 / (L * L);
    const auto point = [&](const std::string& profile, const std::string& cls, double speed) {
      return json{{"point_id", "p" + std::to_string(i++)},
                  {"profile", profile},
                  {"kC", 0.04},
                  {"k_sigma", 0.0},
                  {"L", L},
                  {"N", static_cast<int>(4 * L)},
                  {"preset", "default"},
                  {"perturbed", false},
                  {"class", cls},
                  {"shape", "oval"},
                  {"rd_pattern", "polarisation"},
                  {"ended_by", "end"},
                  {"engine_version", "t"},
                  {"classifier_version", "3"},
                  {"analysis", {{"metrics", {{"mean_speed", speed}}}}},
                  {"parameters", {{"/domain/L", L}}}};
    };
    pts.push_back(point("rotation", L == 16 ? "circular_runner" : "persistent_runner", v));
    pts.push_back(point("oscillation", "stationary", 0.01));
  }
  write_text(root / "results" / "data" / "ladder.json",
             json{{"format", "amoeba-result-table/1"},
                  {"sweep", "ladder"},
                  {"unfinished", 0},
                  {"session",
                   {{"command", "sweep"},
                    {"started_at", "2026-01-01T10:00:00Z"},
                    {"stopped_at", "2026-01-01T10:03:30Z"},
                    {"workers", 2}}},
                  {"points", pts}}
                 .dump());
}

TEST(Publish, PartsAreRemadeFromTheTablesAndCheckFindsTheOneThatDiffers) {
  TempDir tmp;
  write_table(tmp.path);
  write_text(tmp.path / "README.md",
             "Took <!-- publish: session ladder -->old<!-- end publish -->, "
             "<!-- publish: count ladder class=stationary -->0<!-- end publish --> stationary.\n"
             "<!-- publish: classes ladder -->\nold table\n<!-- end publish -->\ntail\n");
  const auto check = [&] {
    return run_amoeba({"publish", "--check", "--root", tmp.path.string()}, tmp.path);
  };
  const auto before = check();
  EXPECT_EQ(before.code, 1) << before.out << before.err;
  EXPECT_NE(before.out.find("README.md:1 session ladder: DIFFERS"), std::string::npos)
      << before.out;
  const auto done = run_amoeba({"publish", "--root", tmp.path.string()}, tmp.path);
  ASSERT_EQ(done.code, 0) << done.err;
  const std::string text = read_text(tmp.path / "README.md");
  EXPECT_NE(
      text.find("Took <!-- publish: session ladder -->3m30s on 2 workers<!-- end publish -->, "
                "<!-- publish: count ladder class=stationary -->4<!-- end publish -->"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("| rotation | 0 | 1 | 3 | 4 |"), std::string::npos) << text;
  EXPECT_NE(text.find("| oscillation | 4 | 0 | 0 | 4 |"), std::string::npos) << text;
  EXPECT_EQ(text.substr(text.size() - 5), "tail\n");
  EXPECT_EQ(check().code, 0);
  // A hand edit inside a part is found, by its line.
  std::string edited = text;
  edited.replace(edited.find("| rotation | 0 | 1"), 18, "| rotation | 0 | 2");
  write_text(tmp.path / "README.md", edited);
  const auto after = check();
  EXPECT_EQ(after.code, 1);
  EXPECT_NE(after.out.find("README.md:2 classes ladder: DIFFERS"), std::string::npos) << after.out;
  EXPECT_NE(after.out.find("README.md:1 session ladder: as published"), std::string::npos);
}

TEST(Publish, TheBoxLadderFindsTheLimitAndTheSmallestBoxThatMeetsIt) {
  TempDir tmp;
  write_table(tmp.path);
  sw::PublishData data(tmp.path);
  const std::string t = sw::find_generator("box-ladder")->make({{"ladder"}, {}}, data);
  // The two largest boxes 32, 64 through v = 0.3 + 10.24 / L^2: the limit comes back exactly.
  EXPECT_NE(t.find("| 0.3 |"), std::string::npos) << t;
  EXPECT_NE(t.find("persistent_runner, 0.31 (+3.3 %)"), std::string::npos) << t;
  // 16: circular against persistent at 32; 24: its class equals that of 48 - which is missing,
  // so it is not tested; 32 against 64: equal, 3.3 % above the limit.
  EXPECT_NE(t.find("L = 16 um: classes differ from 2 L at 1 of the 2 points that ran in both"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("L = 24 um: classes not tested (no point ran in a box of 48 um)"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("L = 32 um: classes differ from 2 L at 0 of the 2 points that ran in both; "
                   "runner speeds within"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("The smallest box that meets both: L = 32 um."), std::string::npos) << t;
  // A tighter tolerance than 32's 3.3 % leaves none.
  const std::string tight =
      sw::find_generator("box-ladder")->make({{"ladder"}, {{"tolerance", "0.03"}}}, data);
  EXPECT_NE(tight.find("No box measured meets both."), std::string::npos) << tight;
}

// A run whose class changes as the box grows moves otherwise (a zig-zag is slower than a straight
// run): the limit is fitted over the boxes of the largest box's class only, and a fit whose
// limit is no speed is no fit.
TEST(Publish, TheBoxLadderFitsTheSpeedOfTheLargestBoxsMotionOnly) {
  TempDir tmp;
  fs::create_directories(tmp.path / "results" / "data");
  const auto table = [&](const std::string& name,
                         const std::vector<std::pair<std::string, double>>& runs) {
    json pts = json::array();
    const double Ls[] = {16, 24, 32, 48, 64};
    for (std::size_t k = 0; k < runs.size(); ++k)
      pts.push_back({{"point_id", "p" + std::to_string(k)},
                     {"profile", "rotation"},
                     {"kC", 0.06},
                     {"k_sigma", -0.05},
                     {"L", Ls[k]},
                     {"N", static_cast<int>(4 * Ls[k])},
                     {"preset", "default"},
                     {"perturbed", false},
                     {"class", runs[k].first},
                     {"shape", "oval"},
                     {"rd_pattern", "polarisation"},
                     {"ended_by", "end"},
                     {"engine_version", "t"},
                     {"classifier_version", "3"},
                     {"analysis", {{"metrics", {{"mean_speed", runs[k].second}}}}},
                     {"parameters", {{"/domain/L", Ls[k]}}}});
    write_text(tmp.path / "results" / "data" / (name + ".json"),
               json{{"format", "amoeba-result-table/1"},
                    {"sweep", name},
                    {"unfinished", 0},
                    {"points", pts}}
                   .dump());
  };
  // Persistent up to 32 um, then a slower zig-zag: only two boxes of its class, which any
  // curve goes through.
  table("zigzag", {{"persistent_runner", 0.82},
                   {"persistent_runner", 0.52},
                   {"persistent_runner", 0.44},
                   {"run_and_turn", 0.385},
                   {"run_and_turn", 0.334}});
  // Speeds that rise again at the largest box: no convergence to fit.
  table("rising", {{"persistent_runner", 0.82},
                   {"persistent_runner", 0.52},
                   {"persistent_runner", 0.44},
                   {"persistent_runner", 0.40},
                   {"persistent_runner", 0.42}});
  // Differences that hardly shrink: the 1 / L^2 law through them ends below zero.
  table("linear", {{"persistent_runner", 0.90},
                   {"persistent_runner", 0.70},
                   {"persistent_runner", 0.50},
                   {"persistent_runner", 0.301},
                   {"persistent_runner", 0.103}});
  sw::PublishData data(tmp.path);
  const std::string z = sw::find_generator("box-ladder")->make({{"zigzag"}, {}}, data);
  EXPECT_NE(z.find("no fit: fewer than 3 boxes of its class"), std::string::npos) << z;
  EXPECT_EQ(z.find(" %)"), std::string::npos) << "a distance from a limit that was not fitted";
  EXPECT_NE(z.find("L = 24 um: classes differ from 2 L at 1 of the 1 points"), std::string::npos)
      << z;
  const std::string r = sw::find_generator("box-ladder")->make({{"rising"}, {}}, data);
  EXPECT_NE(r.find("no fit: not converging monotonically"), std::string::npos) << r;
  const std::string l = sw::find_generator("box-ladder")->make({{"linear"}, {}}, data);
  EXPECT_NE(l.find("no fit: the 1 / L^2 limit is not a speed"), std::string::npos) << l;
  EXPECT_EQ(l.find(" %)"), std::string::npos) << l;
}

TEST(Publish, StatisticsAndOnePointsClassComeFromTheTable) {
  TempDir tmp;
  write_table(tmp.path);
  sw::PublishData data(tmp.path);
  const auto make = [&](const char* name, sw::GeneratorArgs a) {
    return sw::find_generator(name)->make(a, data);
  };
  // Stationary speeds are 0.01 at every box: sum over 4 points 0.04; the runners' median is
  // that of 0.3 + 10.24 / L^2 at L = 24 and 32.
  EXPECT_EQ(make("stat", {{"ladder", "mean_speed"}, {{"class", "stationary"}}}), "0.04");
  const double median = 0.3 + 0.5 * (10.24 / (24.0 * 24.0) + 10.24 / (32.0 * 32.0));
  EXPECT_EQ(make("stat", {{"ladder", "mean_speed"},
                          {{"profile", "rotation"}, {"of", "median"}, {"digits", "6"}}}),
            amoeba::format_number(median, 6));
  EXPECT_EQ(make("stat", {{"ladder", "mean_speed"}, {{"of", "max"}, {"scale", "1000"}}}),
            amoeba::format_number(1000 * (0.3 + 10.24 / (16.0 * 16.0)), 3));
  EXPECT_EQ(make("class", {{"ladder"}, {{"profile", "rotation"}, {"L", "16"}}}), "circular_runner");
  EXPECT_THROW(make("class", {{"ladder"}, {{"profile", "rotation"}}}), amoeba::InputError);
  EXPECT_THROW(make("stat", {{"ladder", "speed"}, {}}), amoeba::InputError);
}

// The claims on two tables side by side: each column is that table's own evaluation (its
// summary is the claims generator's headline), and a table whose runners all became
// stationary moves verdicts.
TEST(Publish, VerdictsPutEachTablesClaimsInAColumnOfItsOwn) {
  TempDir tmp;
  write_table(tmp.path);
  const fs::path file = tmp.path / "results" / "data" / "ladder.json";
  json t = json::parse(read_text(file));
  for (auto& p : t["points"]) p["class"] = "stationary";
  t["sweep"] = "still";
  write_text(tmp.path / "results" / "data" / "still.json", t.dump());
  sw::PublishData data(tmp.path);
  const std::string v = sw::find_generator("verdicts")->make({{"ladder", "still"}, {}}, data);
  const auto headline = [&](const std::string& name) {
    const std::string c = sw::find_generator("claims")->make({{name}, {}}, data);
    return c.substr(2, c.find("**", 2) - 2);  // "**43 claims: ...** (...)"
  };
  EXPECT_NE(v.find("| all | " + headline("ladder") + " | " + headline("still") + " |"),
            std::string::npos)
      << v;
  EXPECT_NE(headline("ladder"), headline("still"));
  EXPECT_NE(v.find("| claim | `ladder` | `still` |"), std::string::npos) << v;
}

// A table whose database was last reclassified records the reclassify's minutes, not the
// sweep's: the session is refused by name instead of published as what the sweep cost.
TEST(Publish, AReclassifySessionIsNotPublishedAsTheSweepsTime) {
  TempDir tmp;
  write_table(tmp.path);
  const fs::path file = tmp.path / "results" / "data" / "ladder.json";
  json t = json::parse(read_text(file));
  t["session"]["command"] = "reclassify";
  write_text(file, t.dump());
  sw::PublishData data(tmp.path);
  try {
    sw::find_generator("session")->make({{"ladder"}, {}}, data);
    ADD_FAILURE() << "a reclassify session was published";
  } catch (const amoeba::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("was last reclassified"), std::string::npos) << e.what();
  }
}

// One corner across boxes: a row per point, in box order, with the point's own numbers.
TEST(Publish, PointsAtOneCornerAreListedOneRowEachByBox) {
  TempDir tmp;
  write_table(tmp.path);
  sw::PublishData data(tmp.path);
  const std::string t = sw::find_generator("points")->make(
      {{"ladder"}, {{"profile", "rotation"}, {"kC", "0.04"}}}, data);
  const auto row = [](double L, const char* cls) {
    return "| rotation | 0.04 | 0 | " + amoeba::format_number(L, 3) +
           " | domain/L = " + amoeba::format_number(L, 3) + ".0 | " + cls + " | - | oval | " +
           amoeba::format_number(0.3 + 10.24 / (L * L), 3) + " | - |";
  };
  std::size_t at = 0;
  for (const auto& [L, cls] :
       std::vector<std::pair<double, const char*>>{{16, "circular_runner"},
                                                   {24, "persistent_runner"},
                                                   {32, "persistent_runner"},
                                                   {64, "persistent_runner"}}) {
    const auto found = t.find(row(L, cls), at);
    ASSERT_NE(found, std::string::npos) << row(L, cls) << "\n" << t;
    at = found;  // in box order
  }
  EXPECT_EQ(t.find("oscillation"), std::string::npos) << t;
  EXPECT_THROW(sw::find_generator("points")->make({{"ladder"}, {{"kC", "0.5"}}}, data),
               amoeba::InputError);
  EXPECT_THROW(sw::find_generator("points")->make({{"ladder"}, {{"kC", "big"}}}, data),
               amoeba::InputError);
}

// Fig. 5D as a table: per k_sigma the pattern and period of each start at one kC; a second box
// at the same couplings must be picked out, not mixed in.
TEST(Publish, RdPeriodsAreTabulatedPerStartAtOneKc) {
  TempDir tmp;
  fs::create_directories(tmp.path / "results" / "data");
  json pts = json::array();
  int i = 0;
  const auto point = [&](const std::string& profile, double kC, double ks, double L,
                         const std::string& pattern, json period) {
    json analysis = {{"metrics", {{"mean_speed", 0.0}}}};
    if (!period.is_null()) analysis["rd_period"] = period;
    pts.push_back({{"point_id", "p" + std::to_string(i++)},
                   {"profile", profile},
                   {"kC", kC},
                   {"k_sigma", ks},
                   {"L", L},
                   {"N", 64},
                   {"preset", "default"},
                   {"perturbed", false},
                   {"class", "stationary"},
                   {"shape", "circular"},
                   {"rd_pattern", pattern},
                   {"ended_by", "end"},
                   {"engine_version", "t"},
                   {"classifier_version", "3"},
                   {"analysis", analysis},
                   {"parameters", {{"/domain/L", L}}}});
  };
  point("rotation", 0, 0.01, 16, "oscillation", 277.86);
  point("rotation", 0, -0.01, 16, "polarisation", nullptr);
  point("oscillation", 0, -0.01, 16, "oscillation", 84.66);
  point("oscillation", 0, 0.01, 16, "oscillation", 83.8);
  point("rotation", 0.04, 0.01, 16, "rotation", 300.0);  // another kC: left out
  point("rotation", 0, 0.01, 24, "rotation", 350.0);     // another box
  write_text(tmp.path / "results" / "data" / "fig5d.json", json{{"format", "amoeba-result-table/1"},
                                                                {"sweep", "fig5d"},
                                                                {"unfinished", 0},
                                                                {"session", json::object()},
                                                                {"points", pts}}
                                                               .dump());
  sw::PublishData data(tmp.path);
  const auto* g = sw::find_generator("rd-periods");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->make({{"fig5d"}, {{"kC", "0"}, {"L", "16"}}}, data),
            "| k_sigma | oscillation start: pattern | period (s) | rotation start: pattern | "
            "period (s) |\n|---|---|---|---|---|\n"
            "| -0.01 | oscillation | 84.7 | polarisation | - |\n"
            "| 0.01 | oscillation | 83.8 | oscillation | 278 |\n");
  EXPECT_THROW(g->make({{"fig5d"}, {{"kC", "0"}}}, data), amoeba::InputError);  // two boxes
  EXPECT_THROW(g->make({{"fig5d"}, {{"kC", "0.5"}}}, data), amoeba::InputError);
}

// The box is a swept key besides the diagram's: each box is a parameter set of its own, scored
// by the paper's claims on its two points.
TEST(Publish, EachParameterSetOfATableIsScoredOnItsOwn) {
  TempDir tmp;
  write_table(tmp.path);
  sw::PublishData data(tmp.path);
  const std::string t = sw::find_generator("sets")->make({{"ladder"}, {}}, data);
  EXPECT_NE(t.find("**4 parameter sets**, best first (8 finished points of "
                   "`results/data/ladder.json`)"),
            std::string::npos)
      << t;
  for (const char* box : {"domain/L = 16.0 | 2 |", "domain/L = 24.0 | 2 |", "domain/L = 32.0 | 2 |",
                          "domain/L = 64.0 | 2 |"})
    EXPECT_NE(t.find(box), std::string::npos) << box << "\n" << t;
  EXPECT_THROW(sw::find_generator("sets")->make({{"ladder"}, {{"by", "L"}}}, data),
               amoeba::InputError);
  // Classes and shapes per set.
  const std::string c = sw::find_generator("classes")->make({{"ladder"}, {{"by", "set"}}}, data);
  EXPECT_NE(c.find("| parameter set | stationary | circular_runner | persistent_runner | all |"),
            std::string::npos)
      << c;
  EXPECT_NE(c.find("| domain/L = 16.0 | 1 | 1 | 0 | 2 |\n| domain/L = 24.0 | 1 | 0 | 1 | 2 |"),
            std::string::npos)
      << c;
  const std::string s =
      sw::find_generator("classes")->make({{"ladder"}, {{"by", "set"}, {"of", "shape"}}}, data);
  EXPECT_NE(s.find("| parameter set | oval | all |"), std::string::npos) << s;
  EXPECT_THROW(sw::find_generator("classes")->make({{"ladder"}, {{"of", "colour"}}}, data),
               amoeba::InputError);
}

// A bench's table quoted in prose: the cell is found by the row's first cell and the column's
// header (spaces as _), each naming exactly one, or by position (#N), in the table asked for;
// a moved bench number is a part that differs.
TEST(Publish, MeasuredQuotesOneCellOfABenchsTable) {
  TempDir tmp;
  write_table(tmp.path);
  write_text(tmp.path / "results" / "bench.md",
             "# A bench\n\n| variant | steps | median user s |\n|---|---|---|\n"
             "| old build, -O2 | 86 822 | 26.14 |\n| new build | 20 619 | 9.62 |\n\ntext\n\n"
             "| second | x |\n|---|---|\n| only | 7 |\n");
  write_text(tmp.path / "README.md",
             "New: <!-- publish: measured bench row=new_build column=median_user_s -->?"
             "<!-- end publish --> s, old <!-- publish: measured bench row=old_build,_-O2 "
             "column=#2 -->?<!-- end publish --> steps, <!-- publish: measured bench row=#1 "
             "column=x table=2 -->?<!-- end publish -->, <!-- publish: measured bench "
             "row=old_build,_-O2 column=median_user_s over=new_build digits=2 -->?"
             "<!-- end publish -->x, <!-- publish: measured bench row=new_build column=#3 "
             "scale=6000 digits=3 -->?<!-- end publish --> cs.\n");
  const auto done = run_amoeba({"publish", "--root", tmp.path.string()}, tmp.path);
  ASSERT_EQ(done.code, 0) << done.err;
  const std::string text = read_text(tmp.path / "README.md");
  EXPECT_NE(text.find("column=median_user_s -->9.62<!-- end publish --> s"), std::string::npos)
      << text;
  EXPECT_NE(text.find("column=#2 -->86 822<!-- end publish --> steps"), std::string::npos) << text;
  EXPECT_NE(text.find("table=2 -->7<!-- end publish -->,"), std::string::npos) << text;
  // Significant digits keep their zeros (2.717 at two digits is 2.7, 26.14 / 9.62), and a
  // large number stays in positional notation (9.62 x 6000 = 57720 at three digits).
  EXPECT_NE(text.find("digits=2 -->2.7<!-- end publish -->x"), std::string::npos) << text;
  EXPECT_NE(text.find("digits=3 -->57700<!-- end publish --> cs"), std::string::npos) << text;
  // The bench is rerun: the prose that quotes it now differs.
  write_text(
      tmp.path / "results" / "bench.md",
      "| variant | steps | median user s |\n|---|---|---|\n| old build, -O2 | 86 822 | 26.14 "
      "|\n| new build | 20 619 | 9.80 |\n\n| second | x |\n|---|---|\n| only | 7 |\n");
  const auto after = run_amoeba({"publish", "--check", "--root", tmp.path.string()}, tmp.path);
  EXPECT_EQ(after.code, 1);
  EXPECT_NE(after.out.find("DIFFERS"), std::string::npos) << after.out;
  const auto refused = [&](const std::string& marker, const std::string& message) {
    const std::string doc = "<!-- publish: " + marker + " -->?<!-- end publish -->\n";
    write_text(tmp.path / "README.md", doc);
    expect_refused({"publish", "--root", tmp.path.string()}, tmp.path, message);
    EXPECT_EQ(read_text(tmp.path / "README.md"), doc);
  };
  refused("measured bench row=newer_build column=steps",
          "README.md:1: measured: results/bench.md table 1: no row 'newer_build' (there: "
          "old_build,_-O2, new_build)");
  refused("measured bench row=new_build column=wall",
          "README.md:1: measured: results/bench.md table 1: no column 'wall'");
  refused("measured bench row=#3 column=steps",
          "README.md:1: measured: results/bench.md table 1: no row #3 (there are 2)");
  refused("measured bench row=new_build column=steps table=3",
          "README.md:1: measured: table: 3 is not a table of results/bench.md (it has 2)");
  refused("measured missing row=#1 column=#1",
          "README.md:1: measured: results/missing.md: cannot be read");
  refused("measured ../bench row=#1 column=#1", "README.md:1: measured: '../bench': a file of");
  refused("measured bench column=#1", "README.md:1: measured: needs row=");
  refused("measured bench row=#1 column=steps digits=2",
          "README.md:1: measured: results/bench.md table 1: the cell '86 822' is not a number");
  refused("measured bench row=#1 column=#3 scale=-1",
          "README.md:1: measured: scale must be a number > 0, got '-1'");
  refused("measured bench row=#1 row=#2 column=#3", "README.md:1: option 'row' given twice");
  refused("measured bench row=#1 column=#3 over=newest",
          "README.md:1: measured: results/bench.md table 1: no over= row 'newest'");
}

// What Markdown makes of a table is what is quoted: names that are numbers are names, a name
// that two rows share is refused, escaped pipes are text, the last cell may lack its pipe, rows
// of dashes and a second header after the first table's rows are data (a new table needs a
// line of its own before it), fenced code is no table, and a cell that holds a publish marker
// is not quoted.
TEST(Publish, MeasuredReadsTablesAsMarkdownDoes) {
  TempDir tmp;
  write_table(tmp.path);
  write_text(tmp.path / "results" / "bench.md",
             "```\n| fenced | x |\n|---|---|\n| no | 0 |\n```\n\n"
             "| N | what | cost |\n|---|---|---|\n| 1 | a \\| b | 10 |\n| 4 | - | 40\n"
             "| - | - | - |\n| 8 | c | 80 |\n| 8 | d | 81 |\n| 16 | e | <!-- publish: count ladder "
             "-->8<!-- end publish --> |\n| next | header |\n|---|---|\n\n| z | 99 |\n|---|---|\n| "
             "y | 98 |\n");
  const auto quote = [&](const std::string& marker) {
    write_text(tmp.path / "README.md", "<!-- publish: " + marker + " -->?<!-- end publish -->\n");
    const auto done = run_amoeba({"publish", "--root", tmp.path.string()}, tmp.path);
    EXPECT_EQ(done.code, 0) << marker << ": " << done.err;
    const std::string text = read_text(tmp.path / "README.md");
    const auto b = text.find(" -->") + 4;
    return text.substr(b, text.find("<!-- end publish -->") - b);
  };
  EXPECT_EQ(quote("measured bench row=4 column=cost"), "40");   // the row named 4, not the 4th
  EXPECT_EQ(quote("measured bench row=#4 column=cost"), "80");  // the 4th: the dashes are data
  EXPECT_EQ(quote("measured bench row=1 column=what"), "a | b");
  EXPECT_EQ(quote("measured bench row=next column=what"), "header");
  EXPECT_EQ(quote("measured bench row=y column=99 table=2"), "98");
  const auto refused = [&](const std::string& marker, const std::string& message) {
    const std::string doc = "<!-- publish: " + marker + " -->?<!-- end publish -->\n";
    write_text(tmp.path / "README.md", doc);
    expect_refused({"publish", "--root", tmp.path.string()}, tmp.path, message);
  };
  refused("measured bench row=8 column=cost",
          "README.md:1: measured: results/bench.md table 1: row '8' names #4, #5; name one by "
          "its position");
  refused("measured bench row=16 column=cost",
          "README.md:1: measured: results/bench.md table 1: the cell at row '16' holds a "
          "publish marker");
  refused("measured bench row=no column=x",  // the fenced table is not read
          "README.md:1: measured: results/bench.md table 1: no column 'x' (there: N, what, cost)");
}

TEST(Publish, BadMarkersAndGeneratorsAreRefusedByDocumentAndLine) {
  TempDir tmp;
  write_table(tmp.path);
  const auto refused = [&](const std::string& doc, const std::string& message) {
    write_text(tmp.path / "README.md", doc);
    expect_refused({"publish", "--root", tmp.path.string()}, tmp.path, message);
    EXPECT_EQ(read_text(tmp.path / "README.md"), doc);  // nothing written
  };
  refused("a\n<!-- publish: count ladder -->1\n", "README.md:2: a publish marker without its");
  refused("<!-- publish: histogram ladder --><!-- end publish -->",
          "README.md:1: no generator 'histogram'");
  refused("<!-- publish: count missing --><!-- end publish -->",
          "README.md:1: results/data/missing.json: no such result table");
  refused("<!-- publish: count ladder colour=red --><!-- end publish -->",
          "README.md:1: count: unknown option 'colour'");
  refused("<!-- publish: box-ladder ladder tolerance=five --><!-- end publish -->",
          "README.md:1: box-ladder: tolerance must be a number in (0, 1), got 'five'");
}

}  // namespace
