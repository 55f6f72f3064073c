// Sweep files: enumeration, point ids, and the bad-input rules (exit 2, key named, nothing
// written).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <map>

#include <set>

#include "helpers.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/plan/sweep_options.hpp"
#include "sweep/plan/plan_check.hpp"
#include "sweep/plan/point_id.hpp"
#include "sweep/store/store.hpp"

namespace {

using namespace sweep_test;
using amoeba::sweep::parse_plan;
namespace sw = amoeba::sweep;

json sweep_doc() {
  return json::parse(R"({
    "base": {"mechanics": {"kC": 0, "k_sigma": 0}, "time": {"end": 5}},
    "axes": {"kC": {"range": [0, 0.04, 3]}, "k_sigma": [-0.03, 0.03],
             "profile": ["rotation", "oscillation"]}})");
}

TEST(Plan, EnumeratesTheCartesianProduct) {
  const auto plan = parse_plan(sweep_doc(), ".", "t");
  const auto points = plan.points();
  ASSERT_EQ(points.size(), 12u);
  std::set<std::string> ids, combos;
  for (const auto& p : points) {
    ids.insert(p.id);
    combos.insert(p.scene["mechanics"]["kC"].dump() + p.scene["mechanics"]["k_sigma"].dump() +
                  p.scene["initial"]["profile"].dump());
    EXPECT_EQ(p.id, amoeba::sweep::point_id(p.scene));
    EXPECT_EQ(p.axes.size(), 3u);
    EXPECT_EQ(p.scene["time"]["end"], 5);
  }
  EXPECT_EQ(ids.size(), 12u);
  EXPECT_EQ(combos.size(), 12u);
  EXPECT_DOUBLE_EQ(points[0].scene["mechanics"]["kC"].get<double>(), 0.0);
}

// `cases`: parameter sets crossed with the axes, each set's points together, its keys
// recorded with the axes (so claims and refinement can tell the sets apart).
TEST(Plan, CasesAreParameterSetsCrossedWithTheAxes) {
  auto doc = sweep_doc();
  doc["base"]["mechanics"]["sigma0"] = 3.0;
  doc["cases"] = json::parse(R"([{}, {"/mechanics/sigma0": 5.0},
                                   {"/mechanics/sigma0": 2.0, "/mechanics/beta": 0.1}])");
  const auto plan = parse_plan(doc, ".", "t");
  const auto points = plan.points();
  ASSERT_EQ(points.size(), 36u);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    ids.insert(p.id);
    const std::size_t set = i / 12;  // every point of a case before the next case's
    const double sigma0 = set == 0 ? 3.0 : set == 1 ? 5.0 : 2.0;
    EXPECT_EQ(p.scene["mechanics"]["sigma0"].get<double>(), sigma0);
    EXPECT_EQ(p.scene["mechanics"].contains("beta"), set == 2);
    EXPECT_EQ(p.axes.size(), 3u + (set == 0 ? 0 : set == 1 ? 1 : 2)) << p.axes.dump();
    if (set > 0) {
      EXPECT_EQ(p.axes["/mechanics/sigma0"], p.scene["mechanics"]["sigma0"]);
    }
  }
  EXPECT_EQ(ids.size(), 36u);
  // The same axes without cases are the first case's points, ids and all.
  auto plain = sweep_doc();
  plain["base"]["mechanics"]["sigma0"] = 3.0;
  const auto base_points = parse_plan(plain, ".", "t").points();
  ASSERT_EQ(base_points.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(base_points[i].id, points[i].id);
}

TEST(Plan, RangesAreTidyAndIntegerRangesStayIntegers) {
  auto doc = sweep_doc();
  doc["axes"] =
      json::parse(R"({"kC": {"range": [0, 0.06, 4]}, "/domain/N": {"range": [32, 64, 3]}})");
  const auto plan = parse_plan(doc, ".", "t");
  ASSERT_EQ(plan.axes.size(), 2u);
  const auto& n = plan.axes[0].pointer == "/domain/N" ? plan.axes[0] : plan.axes[1];
  const auto& kc = plan.axes[0].pointer == "/domain/N" ? plan.axes[1] : plan.axes[0];
  EXPECT_EQ(n.values, (std::vector<json>{32, 48, 64}));
  EXPECT_TRUE(n.values[1].is_number_integer());
  EXPECT_EQ(kc.values[1].dump(), "0.02");
  EXPECT_EQ(kc.values[3].dump(), "0.06");
}

TEST(Plan, APresetKeyOrAxisChoosesEveryPointsPreset) {
  auto doc = sweep_doc();
  doc["preset"] = "fast";
  for (const auto& p : parse_plan(doc, ".", "t").points()) EXPECT_EQ(p.scene["preset"], "fast");
  doc.erase("preset");
  doc["axes"] = json::parse(R"({"preset": ["fast", "accurate"], "kC": [0.02]})");
  const auto points = parse_plan(doc, ".", "t").points();
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].scene["preset"], "fast");
  EXPECT_EQ(points[1].scene["preset"], "accurate");
  EXPECT_NE(points[0].id, points[1].id);
  doc["preset"] = 3;
  EXPECT_THROW(parse_plan(doc, ".", "t"), amoeba::InputError);
}

TEST(Plan, ReplicatesAreSeedsOfTheInitialNoise) {
  auto doc = sweep_doc();
  doc["base"]["initial"] = {{"perturbation", {{"noise", 0.01}}}};
  doc["axes"] = json::parse(R"({"kC": [0.02, 0.04], "replicates": 3})");
  const auto points = parse_plan(doc, ".", "t").points();
  ASSERT_EQ(points.size(), 6u);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(points[i].scene["seed"], static_cast<int>(i % 3) + 1);
    EXPECT_EQ(points[i].axes["/seed"], static_cast<int>(i % 3) + 1);
    ids.insert(points[i].id);
  }
  EXPECT_EQ(ids.size(), 6u);
  doc["axes"]["replicates"] = {7, 11};
  EXPECT_EQ(parse_plan(doc, ".", "t").points()[1].scene["seed"], 11);
  // Refused: no noise to seed, a count out of range, seeds that are not seeds.
  const std::pair<json, std::string> bad[] = {
      {3, "sweep.axes.replicates: the scene's initial perturbation has no noise"},
      {0, "sweep.axes.replicates: must be a count in [1, 10000] or a list of seeds"},
      {json::array({1.5}), "sweep.axes.replicates: must be a count"},
      {json::array({-1}), "sweep.axes.replicates: must be a count"},
      {json::array({2, 2}), "sweep.axes.replicates: value 2 listed twice"},
      {"3", "sweep.axes.replicates: must be a count"}};
  for (const auto& [spec, message] : bad) {
    auto d = doc;
    if (message.find("no noise") != std::string::npos) d["base"].erase("initial");
    d["axes"]["replicates"] = spec;
    try {
      parse_plan(d, ".", "t");
      ADD_FAILURE() << spec << " accepted";
    } catch (const amoeba::InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
}

// `run_length` turns early stop on; its options are all optional, and every point's end is known.
TEST(Plan, RunLengthIsReadWithItsDefaults) {
  const auto none = sw::parse_plan(json::parse(R"({"base": {}, "axes": {}})"), ".", "x");
  EXPECT_FALSE(none.limits.run_length);
  const auto plan = sw::parse_plan(
      json::parse(
          R"({"base": {"time": {"end": 1000}}, "axes": {"/output/snapshot_interval": [5, 10]},
                      "run_length": {"periods": 3, "extend_to": 2000}})"),
      ".", "x");
  ASSERT_TRUE(plan.limits.run_length);
  const amoeba::analysis::RunLengthPolicy defaults;
  EXPECT_EQ(plan.limits.run_length->periods, 3);
  EXPECT_EQ(plan.limits.run_length->extend_to, 2000);
  EXPECT_EQ(plan.limits.run_length->check_interval, defaults.check_interval);
  EXPECT_EQ(plan.limits.run_length->persistence_time, defaults.persistence_time);
  // What the task file repeats reads back as the same policy.
  const auto again = sw::parse_run_length(amoeba::analysis::to_json(*plan.limits.run_length), "t");
  EXPECT_EQ(amoeba::analysis::to_json(again), amoeba::analysis::to_json(*plan.limits.run_length));
}

// The run-length defaults the sweep file documents are the policy's own (one declaration).
TEST(Plan, TheRunLengthDefaultsAreThePolicysOwn) {
  const json props = amoeba::sweep::sweep_schema()["properties"]["run_length"]["properties"];
  const json policy = amoeba::analysis::to_json(amoeba::analysis::RunLengthPolicy{});
  ASSERT_EQ(props.size(), policy.size());
  for (const auto& [key, value] : policy.items()) EXPECT_EQ(props[key]["default"], value) << key;
  const json limits = amoeba::sweep::sweep_schema()["properties"]["limits"]["properties"];
  EXPECT_EQ(limits["timeout_s"]["default"], amoeba::sweep::Limits{}.timeout_s);
  EXPECT_EQ(limits["max_retries"]["default"], amoeba::sweep::Limits{}.max_retries);
}

TEST(PointId, StableAcrossKeyOrderAndKnownValue) {
  const json a = json::parse(R"({"x": 1, "y": {"b": 2, "a": [1, 2]}})");
  const json b = json::parse(R"({"y": {"a": [1, 2], "b": 2}, "x": 1})");
  EXPECT_EQ(amoeba::sweep::point_id(a), amoeba::sweep::point_id(b));
  EXPECT_NE(amoeba::sweep::point_id(a), amoeba::sweep::point_id(json::parse(R"({"x": 2})")));
  // Pinned: a change of hash or canonical form would silently re-run every stored sweep.
  EXPECT_EQ(amoeba::sweep::fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(amoeba::sweep::fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(amoeba::sweep::point_id(a), amoeba::sweep::point_id(json::parse(a.dump())));
  EXPECT_EQ(amoeba::sweep::point_id(a).size(), 16u);
}

TEST(Plan, EditingTheSweepAddsOnlyTheNewPoints) {
  TempDir tmp;
  amoeba::sweep::Store store(tmp.path / "s.db", amoeba::sweep::Database::Mode::ReadWrite);
  const auto first = parse_plan(sweep_doc(), ".", "t").points();
  EXPECT_EQ(store.add_points(first, tmp.path), 12);
  EXPECT_EQ(store.add_points(first, tmp.path), 0);
  // Refine kC from 3 to 5 values: 0, 0.02, 0.04 stay, 0.01 and 0.03 are new (2 x 2 x 2 points).
  auto edited = sweep_doc();
  edited["axes"]["kC"]["range"] = {0, 0.04, 5};
  const auto second = parse_plan(edited, ".", "t").points();
  std::set<std::string> old_ids;
  for (const auto& p : first) old_ids.insert(p.id);
  int shared = 0;
  for (const auto& p : second) shared += static_cast<int>(old_ids.count(p.id));
  EXPECT_EQ(shared, 12);
  EXPECT_EQ(store.add_points(second, tmp.path), 8);
  EXPECT_EQ(store.counts()[amoeba::sweep::PointState::Pending], 20);
}

TEST(Plan, SetFixesAndRemovesKeysBeforeTheAxes) {
  auto doc = sweep_doc();
  doc["base"]["initial"] = {{"levels", {{"a", 1}}}, {"seed", 3}};
  doc["set"] = {{"/initial/levels", nullptr}, {"/time/end", 9}, {"/absent", nullptr}};
  const auto points = parse_plan(doc, ".", "t").points();
  for (const auto& p : points) {
    EXPECT_FALSE(p.scene["initial"].contains("levels"));
    EXPECT_EQ(p.scene["initial"]["seed"], 3);
    EXPECT_EQ(p.scene["time"]["end"], 9);
    EXPECT_FALSE(p.scene.contains("absent"));
  }
}

TEST(Plan, ShippedExamplesHaveTheirSizes) {
  for (const auto& [name, count] : {std::pair{"default", 18u}, std::pair{"paper", 286u}}) {
    std::ifstream in(std::string(AMOEBA_SOURCE_DIR) + "/sweep/examples/" + name + ".json");
    json doc = json::parse(in);
    EXPECT_EQ(doc["base"], "../../engine/scenes/motile.json");
    doc["base"] = json::object();  // the calibrated scene is the engine's; the axes are ours
    const auto plan = parse_plan(doc, ".", name);
    EXPECT_EQ(plan.points().size(), count) << name;
    EXPECT_EQ(plan.name, name);
  }
}

// Every sweep file the repository ships (examples, the labelled set's, the reproduction's) loads
// with its real base scene, has the size its description gives and passes the whole check.
TEST(Plan, EveryShippedSweepFileLoadsWithItsSize) {
  const std::map<std::string, std::size_t> sizes{
      {"sweep/examples/default.json", 18},
      {"sweep/examples/paper.json", 286},
      {"sweep/examples/paper-unbounded.json", 286},
      {"sweep/examples/paper-border-probe.json", 50},
      {"sweep/examples/paper-border-window.json", 81},
      {"sweep/examples/fig5d.json", 22},
      {"sweep/examples/oscillation-symmetric.json", 15},
      {"sweep/examples/border-rotation-accurate.json", 8},
      {"sweep/examples/border-oscillation-accurate.json", 2},
      {"sweep/examples/chemotaxis.json", 6},
      {"sweep/examples/box-ladder.json", 48},
      {"sweep/examples/box-ladder-64.json", 4},
      {"sweep/examples/search-mechanics.json", 560},
      {"sweep/examples/search-combined.json", 160},
      {"sweep/examples/search-kc-stretch.json", 240},
      {"sweep/examples/search-kc-stretch-rerun.json", 30},
      {"sweep/examples/search-box24.json", 120},
      {"sweep/examples/protein-totals.json", 24},
      {"sweep/examples/corner-box24-default.json", 12},
      {"sweep/examples/corner-box48.json", 9},
      {"sweep/examples/flow-images.json", 16},
      {"sweep/examples/flow-images-corner.json", 5},
      {"sweep/examples/corner-unbounded.json", 12},
      {"sweep/examples/corner-unbounded-box24.json", 6},
      {"sweep/examples/diagram-box24.json", 162},
      {"sweep/examples/oscillation-noise.json", 40},
      {"sweep/examples/search-eps.json", 120},
      {"sweep/examples/search-ksigma-stretch.json", 80},
      {"sweep/examples/repertoire-box24.json", 40},
      {"sweep/examples/heldout-batch9.json", 40},
      {"sweep/examples/paper-x1-box24.json", 162},
      {"sweep/examples/edge-check-box24.json", 15},
      {"sweep/examples/oscillation-totals.json", 16},
      {"sweep/examples/paper-oscillation-x1.json", 154},
      {"sweep/examples/paper-oscillation-x08.json", 154},
      {"sweep/examples/edge-check-box16.json", 15},
      {"tests/analysis/labelled/sweeps/rotation.json", 20},
      {"tests/analysis/labelled/sweeps/oscillation.json", 15},
      {"tests/analysis/labelled/sweeps/polarisation.json", 4}};
  const fs::path root(AMOEBA_SOURCE_DIR);
  std::size_t seen = 0;
  for (const char* dir : {"sweep/examples", "tests/analysis/labelled/sweeps"})
    for (const auto& e : fs::directory_iterator(root / dir)) {
      if (e.path().extension() != ".json") continue;
      const std::string rel = fs::relative(e.path(), root).string();
      const auto it = sizes.find(rel);
      ASSERT_NE(it, sizes.end()) << rel << ": a shipped sweep file this test does not know";
      const auto plan = amoeba::sweep::load_plan(e.path());
      EXPECT_EQ(plan.points().size(), it->second) << rel;
      // Every point is a scene the engine accepts, long enough to classify (nothing is run).
      EXPECT_NO_THROW(amoeba::sweep::check_points(plan, plan.points(), "runs")) << rel;
      ++seen;
    }
  EXPECT_EQ(seen, sizes.size());
}

// A committed result table (results/data/NAME.json) records the points its sweep file planned
// when it was made. If a later change to a base scene changed those points (the motile scene's
// flow lost its periodic images, and the older sweeps pin `/effects/flow` to keep them), the
// table would no longer describe the file's points: every table point on the file's kC x k_sigma
// grid must carry a point name the file still plans (refinement points lie between grid lines).
TEST(Plan, EveryCommittedTableNamesPointsItsSweepFileStillPlans) {
  const fs::path root(AMOEBA_SOURCE_DIR);
  std::size_t tables = 0;
  for (const auto& e : fs::directory_iterator(root / "sweep/examples")) {
    if (e.path().extension() != ".json") continue;
    const fs::path table = root / "results/data" / e.path().filename();
    if (!fs::exists(table)) continue;
    const auto plan = amoeba::sweep::load_plan(e.path());
    std::set<std::string> ids;
    std::vector<double> kcs, ksigmas;
    for (const auto& p : plan.points()) {
      ids.insert(p.id);
      kcs.push_back(p.scene["mechanics"]["kC"].get<double>());
      ksigmas.push_back(p.scene["mechanics"]["k_sigma"].get<double>());
    }
    const auto on_grid = [](const std::vector<double>& grid, double v) {
      return std::any_of(grid.begin(), grid.end(),
                         [v](double g) { return std::abs(g - v) < 1e-12; });
    };
    std::ifstream in(table);
    const json doc = json::parse(in);
    std::size_t checked = 0;
    for (const auto& p : doc.at("points")) {
      if (!on_grid(kcs, p.at("kC").get<double>()) ||
          !on_grid(ksigmas, p.at("k_sigma").get<double>()))
        continue;
      EXPECT_TRUE(ids.count(p.at("point_id").get<std::string>()))
          << table.filename().string() << ": point " << p.at("point_id") << " at kC " << p.at("kC")
          << ", k_sigma " << p.at("k_sigma") << " is not a point of "
          << e.path().filename().string();
      ++checked;
    }
    EXPECT_GT(checked, 0u) << table.filename().string();
    ++tables;
  }
  EXPECT_GE(tables, 20u);
}

struct BadCase {
  BadCase(std::string s, std::string k, std::string a = "")
      : sweep(std::move(s)), key(std::move(k)), also(std::move(a)) {}
  std::string sweep;
  std::string key;   // the message must start with this key path
  std::string also;  // and contain this (file-level errors name the file first)
};

// 101 cases of a 1000-value axis: 101 000 points.
std::string too_many_case_points() {
  json doc = json::parse(R"({"base": {}, "axes": {"kC": {"range": [0, 1, 1000]}}})");
  for (int i = 0; i <= 100; ++i) doc["cases"].push_back({{"/mechanics/nu", i + 1}});
  return doc.dump();
}

TEST(Plan, BadSweepFilesExitTwoNamingTheKeyAndWriteNothing) {
  const BadCase cases[] = {
      {R"([1, 2])", "sweep: must be a JSON object"},
      {R"({"base": {}, "axes": {}, "extra": 1})", "sweep.extra: unknown key"},
      {R"({"axes": {}})", "sweep.base: required value is missing"},
      {R"({"base": {}})", "sweep.axes: required value is missing"},
      {R"({"base": 3, "axes": {}})", "sweep.base: must be a scene object"},
      {R"({"base": "missing.json", "axes": {}})", "sweep.base: cannot read file"},
      {R"({"base": {}, "axes": []})", "sweep.axes: must be an object"},
      {R"({"base": {}, "axes": {"kC": 0.1}})", "sweep.axes.kC: must be a list of values"},
      {R"({"base": {}, "axes": {"kC": []}})", "sweep.axes.kC: must list at least one value"},
      {R"({"base": {}, "axes": {"kC": {"range": [0, 1, 0]}}})",
       "sweep.axes.kC.range: must be [start, stop, count] with count in [1, 10000]"},
      {R"({"base": {}, "axes": {"kC": {"range": [0, 1]}}})",
       "sweep.axes.kC.range: must be [start, stop, count] with count in [1, 10000]"},
      {R"({"base": {}, "axes": {"kC": {"range": ["0", 1, 3]}}})",
       "sweep.axes.kC.range: must be [start, stop, count]"},
      {R"({"base": {}, "axes": {"kC": {"range": [0, 1, 2.5]}}})",
       "sweep.axes.kC.range: must be [start, stop, count]"},
      {R"({"base": {}, "axes": {"kC": {"ragne": [0, 1, 2]}}})", "sweep.axes.kC.ragne: unknown key"},
      {R"({"base": {}, "axes": {"kc": [1]}})", "sweep.axes.kc: unknown axis"},
      {R"({"base": {}, "axes": {"/a~2": [1]}})",
       "sweep.axes./a~2: '/a~2' is not a valid JSON pointer"},
      {R"({"base": {}, "axes": {"kC": [1], "/mechanics/kC": [2]}})",
       "sweep.axes.kC: same scene key /mechanics/kC"},
      {R"({"base": {}, "axes": {"kC": [1, 1]}})", "sweep.axes.kC: value 1 listed twice"},
      {R"({"base": {"mechanics": 1}, "axes": {"kC": [1]}})", "sweep.axes.kC: cannot set"},
      {R"({"base": {}, "axes": {}, "limits": {"timeout_s": 0}})",
       "sweep.limits.timeout_s: must be in (0, 1e+07], got 0"},
      {R"({"base": {}, "axes": {}, "limits": {"max_retries": -1}})",
       "sweep.limits.max_retries: must be in [0, 100], got -1"},
      {R"({"base": {}, "axes": {}, "limits": {"retries": 1}})",
       "sweep.limits.retries: unknown key (allowed: timeout_s, max_retries, memory_mb)"},
      {R"({"base": {}, "axes": {}, "set": {"time": 1}})",
       "sweep.set.time: 'time' is not a valid JSON pointer"},
      {R"({"base": {}, "axes": {}, "name": 7})", "sweep.name: must be a string, got 7"},
      {R"({"base": {}, "axes": {}, "name": ""})", "sweep.name: must be a non-empty string"},
      {R"({"base": {}, "axes": {}, "preset": "fastest"})",
       "sweep.preset: must be one of fast, default, accurate, got \"fastest\""},
      {R"({"base": {}, "axes": {}, "limits": {"memory_mb": 32}})",
       "sweep.limits.memory_mb: must be in [64, 1048576], got 32"},
      {R"({"base": {}, "axes": {)", "sweep: '"},  // not JSON: "sweep: 'FILE' is not valid JSON"
      // Hostile files (crashes with SIGABRT/SIGSEGV or runaway memory before).
      {R"({"base": {}, "axes": {"kC": [1e999]}})", "sweep: '", "number overflow parsing '1e999'"},
      {R"({"base": {}, "axes": {"kC": )" + std::string(50000, '[') + std::string(50000, ']') + "}}",
       "sweep: '", "JSON nested deeper than 64 levels"},
      {"", "sweep: '", "not valid JSON"},
      {std::string("\x89HDF\r\n\x1a\n\x00\x00\xff", 11), "sweep: '", "not valid JSON"},
      {"{\"base\": {}, \"axes\": {\"kC\": [\"\xff\"]}}", "sweep: '", "not valid JSON"},
      {R"({"base": {}, "base": {}, "axes": {}})", "sweep: '", "key \"base\" given twice"},
      {R"({"base": ".", "axes": {}})", "sweep.base: '", "is a directory"},
      {R"({"base": [], "axes": {}})", "sweep.base: must be a scene object"},
      {R"({"base": {}, "axes": {"kC": {"range": [0, 1, 18446744073709551615]}}})",
       "sweep.axes.kC.range: must be [start, stop, count] with count in [1, 10000]"},
      {R"({"base": {}, "axes": {"kC": {"range": [0, 1, 10001]}}})",
       "sweep.axes.kC.range: must be [start, stop, count] with count in [1, 10000]"},
      {R"({"base": {}, "axes": {"kC": {"range": [0, 1, 1000]},)"
       R"( "k_sigma": {"range": [0, 1, 1000]}}})",
       "sweep.axes.k_sigma: the axes give more than 100000 points"},
      {R"({"base": {"cell": {"center": [1, 2]}}, "axes": {"/cell/center/999999999": [1]}})",
       "sweep.axes./cell/center/999999999: cannot set /cell/center/999999999"},
      {R"({"base": {"cell": {"center": [1, 2]}}, "axes": {}, "set": {"/cell/center/x": 1}})",
       "sweep.set./cell/center/x: cannot set"},
      {R"({"base": {"cell": {"center": [1, 2]}}, "axes": {}, "set": {"/cell/center/0": null}})",
       "sweep.set./cell/center/0: null removes an object key"},
      {R"({"base": {}, "axes": {}, "set": {"": null}})", "sweep.set.: null removes an object key"},
      {R"({"base": {}, "axes": {}, "limits": {"timeout_s": 1e300}})",
       "sweep.limits.timeout_s: must be in (0, 1e+07], got 1e+300"},
      {R"({"base": {}, "axes": {}, "limits": {"max_retries": 18446744073709551615}})",
       "sweep.limits.max_retries: must be in [0, 100], got 18446744073709551615"},
      {R"({"base": {}, "axes": {"k\nC": [1]}})", "sweep.axes.k?C: unknown axis"},
      // Early stop and extension.
      {R"({"base": {"time": {"end": 100}}, "axes": {}, "run_length": 5})",
       "sweep.run_length: must be an object"},
      {R"({"base": {"time": {"end": 100}}, "axes": {}, "run_length": {"period": 2}})",
       "sweep.run_length.period: unknown key"},
      {R"({"base": {"time": {"end": 100}}, "axes": {}, "run_length": {"check_interval": 0}})",
       "sweep.run_length.check_interval: must be in (0, 1e+07], got 0"},
      {R"({"base": {"time": {"end": 100}}, "axes": {}, "run_length": {"periods": 0.5}})",
       "sweep.run_length.periods: must be in [1, 10000], got 0.5"},
      {R"({"base": {"time": {"end": 100}}, "axes": {}, "run_length": {"max_margin_drop": 2}})",
       "sweep.run_length.max_margin_drop: must be in [0, 1], got 2"},
      {R"({"base": {"time": {"end": 100}}, "axes": {}, "run_length": {"min_margin": "0.1"}})",
       "sweep.run_length.min_margin: must be a number, got \"0.1\""},
      {R"({"base": {"time": {"end": 100}}, "axes": {}, "run_length": {"extend_to": -1}})",
       "sweep.run_length.extend_to: must be in [0, 1e+07], got -1"},
      // Cases.
      {R"({"base": {}, "axes": {}, "cases": []})", "sweep.cases: must be a non-empty list"},
      {R"({"base": {}, "axes": {}, "cases": {"/mechanics/nu": 2}})",
       "sweep.cases: must be a non-empty list of at most 1000 objects"},
      {R"({"base": {}, "axes": {}, "cases": [3]})", "sweep.cases[0]: must be a non-empty list"},
      {R"({"base": {}, "axes": {}, "cases": [{"nu": 2}]})",
       "sweep.cases[0].nu: must be a JSON pointer"},
      {R"({"base": {}, "axes": {"kC": [1]}, "cases": [{}, {"/mechanics/kC": 2}]})",
       "sweep.cases[1]./mechanics/kC: is the key of axis kC"},
      {R"({"base": {}, "axes": {}, "cases": [{"/mechanics/nu": null}]})",
       "sweep.cases[0]./mechanics/nu: must be a value"},
      {R"({"base": {}, "axes": {}, "cases": [{"/mechanics/nu": 2}, {}, {"/mechanics/nu": 2}]})",
       "sweep.cases[2]: is the same parameter set as cases[0]"},
      {R"({"base": {"cell": {"center": [1, 2]}}, "axes": {}, "cases": [{"/cell/center/7": 1}]})",
       "sweep.cases[0]./cell/center/7: cannot set"},
      {too_many_case_points(), "sweep.cases: the cases and axes give more than 100000 points"},
      {R"({"base": {}, "axes": {}, "cases": [{"/time/end": 50}, {}], "run_length": {}})",
       "sweep.run_length: needs /time/end in the scene"},
      // A case's own snapshot interval is checked against the looks, though another case
      // leaves it unset (before, one unset case hid the others').
      {R"({"base": {"time": {"end": 100}}, "axes": {}, "run_length": {"check_interval": 40},)"
       R"( "cases": [{}, {"/output/snapshot_interval": 3}]})",
       "sweep.run_length.check_interval: must be a multiple of /output/snapshot_interval"},
      {R"({"base": {}, "axes": {}, "run_length": {}})",
       "sweep.run_length: needs /time/end in the scene"},
      {R"({"base": {}, "axes": {"/time/end": [100, "long"]}, "run_length": {}})",
       "sweep.run_length: needs /time/end to be a number > 0, got \"long\""},
      {R"({"base": {"time": {"end": 100}, "output": {"snapshot_interval": 30}}, "axes": {},)"
       R"( "run_length": {}})",
       "sweep.run_length.check_interval: must be a multiple of /output/snapshot_interval (30"},
      {R"({"base": {"time": {"end": 100}, "output": {"snapshot_interval": 10}}, "axes": {},)"
       R"( "run_length": {"check_interval": 50}})",
       "sweep.run_length.check_interval: must be at least 7 x /output/snapshot_interval (10"},
  };
  TempDir tmp;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.sweep);
    const fs::path file = tmp.path / "bad.json";
    write_text(file, c.sweep);
    const fs::path db = tmp.path / "out" / "bad.db";
    const auto r = run_amoeba({"sweep", file.string(), "--db", db.string(), "--quiet"}, tmp.path);
    EXPECT_FALSE(r.signaled);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err.rfind(c.key, 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.also), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(tmp.path / "out")) << "nothing may be written";
  }
}

}  // namespace
