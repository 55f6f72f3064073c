// Sweep files well-formed but wrong in meaning are refused whole, before anything is written:
// exit 2, one line naming the sweep key, the point and the rule, no database, no run folder.
// Also every shipped sweep file, mutated the ways a new user gets one wrong.
#include <gtest/gtest.h>

#include "analysis/analyze.hpp"
#include "helpers.hpp"

namespace {

using namespace sweep_test;

// `amoeba sweep` on `doc` (written to DIR/name) is refused with `message`; its --db folder
// stays empty.
void expect_sweep_refused(const fs::path& dir, const json& doc, const std::string& message,
                          const std::string& name = "s.json") {
  const fs::path file = dir / name, out = dir / "out";
  write_text(file, doc.dump(1));
  fs::create_directories(out);
  expect_refused({"sweep", file.string(), "--db", (out / "s.db").string(), "--quiet"}, dir,
                 message);
  EXPECT_TRUE(fs::is_empty(out)) << "no database, no run folder";
}

json sweep_of(const json& base, const json& axes, const json& set = json::object()) {
  return {{"base", base}, {"axes", axes}, {"set", set}};
}

TEST(PlanCheck, TheBaseMustBeASceneNotASweepFileOrOtherJson) {
  TempDir tmp;
  const json inner = sweep_of(small_scene(2.0), {{"/species/a/D", {0.07}}});
  write_text(tmp.path / "inner.json", inner.dump());
  expect_sweep_refused(tmp.path, sweep_of("inner.json", {{"kC", {0.01}}}),
                       "sweep.base: is a sweep file 'inner.json', not a scene");
  expect_sweep_refused(tmp.path, sweep_of({{"format", "amoeba-task/1"}}, {{"kC", {0.01}}}),
                       "sweep.base: is not a scene: 'format' is no scene key");
  expect_sweep_refused(tmp.path, sweep_of(json::object(), {{"kC", {0.01}}}),
                       "sweep.base: at point kC=0.01: scene.domain: required object is missing");
}

TEST(PlanCheck, EveryPointerMustNameADeclaredSceneKey) {
  TempDir tmp;
  const json base = small_scene(2.0);
  expect_sweep_refused(tmp.path, sweep_of(base, {{"/mechanics/kc", {0.01}}}),
                       "sweep.axes./mechanics/kc: /mechanics/kc names no key of the scene (did "
                       "you mean /mechanics/kC?)");
  expect_sweep_refused(tmp.path, sweep_of(base, json::object(), {{"/tme/end", 3}}),
                       "sweep.set./tme/end: /tme/end names no key of the scene (did you mean "
                       "/time/end?)");
  expect_sweep_refused(tmp.path, sweep_of(base, {{"/preset/x", {1}}}),
                       "sweep.axes./preset/x: /preset/x: /preset is a single value, it has no key "
                       "'x'");
  expect_sweep_refused(tmp.path, sweep_of(base, {{"/effects/difusion/scheme", {"explicit"}}}),
                       "(did you mean /effects/diffusion/scheme?)");
}

// A case's keys are checked like an axis' and named by the case they came from.
TEST(PlanCheck, ACaseIsNamedByItsIndexAndKey) {
  TempDir tmp;
  const json base = small_scene(2.0);
  json doc = sweep_of(base, {{"kC", {0.01}}});
  doc["cases"] = json::parse(R"([{}, {"/mechanics/sigmo": 2}])");
  expect_sweep_refused(tmp.path, doc,
                       "sweep.cases[1]./mechanics/sigmo: /mechanics/sigmo names no key of the "
                       "scene (did you mean /mechanics/sigma0?)");
  doc["cases"] = json::parse(R"([{"/mechanics/nu": 1}, {"/mechanics/nu": -2}])");
  expect_sweep_refused(tmp.path, doc,
                       "sweep.cases[1]./mechanics/nu: at point kC=0.01, /mechanics/nu=-2: "
                       "scene.mechanics.nu: must be > 0");
}

TEST(PlanCheck, EveryPointPassesTheEnginesOwnSceneValidator) {
  TempDir tmp;
  const json base = small_scene(2.0);
  // Strings for a number: named at the first point, with the engine's rule.
  expect_sweep_refused(tmp.path, sweep_of(base, {{"kC", {"0.01", "0.02"}}}),
                       "sweep.axes.kC: at point kC=\"0.01\": scene.mechanics.kC: must be a number");
  // The second point only: the sweep is checked whole, so the first never runs.
  expect_sweep_refused(tmp.path, sweep_of(base, {{"/species/a/D", {0.07, -1}}}),
                       "sweep.axes./species/a/D: at point /species/a/D=-1: scene.species.a.D: "
                       "must be > 0");
  expect_sweep_refused(tmp.path, sweep_of(base, {{"/domain/N", {32, -4}}}),
                       "sweep.axes./domain/N: at point /domain/N=-4: scene.domain.N: must be in");
  // An effect's own option, checked where the engine builds the effect.
  expect_sweep_refused(tmp.path, sweep_of(base, {{"/effects/diffusion/scheme", {"bogus"}}}),
                       "sweep.axes./effects/diffusion/scheme: at point "
                       "/effects/diffusion/scheme=\"bogus\": scene.effects.diffusion.scheme:");
}

TEST(PlanCheck, ARunTooShortForTheClassifierIsRefusedBeforeItIsPaidFor) {
  TempDir tmp;
  const std::string need = std::to_string(amoeba::analysis::min_snapshots());
  // The 20 s frozen run with a snapshot every 5 s: 5 snapshots.
  expect_sweep_refused(
      tmp.path, sweep_of(small_scene(20.0), json::object(), {{"/output/snapshot_interval", 5.0}}),
      "sweep.set./output/snapshot_interval: at the only point: time.end 20.0 s at "
      "output.snapshot_interval 5.0 s gives 5 snapshots; the classifier needs at "
      "least " +
          need);
  expect_sweep_refused(tmp.path, sweep_of(small_scene(2.0), {{"/time/end", {2.0, 0.6}}}),
                       "sweep.axes./time/end: at point /time/end=0.6: time.end 0.6 s at "
                       "output.snapshot_interval 0.2 s gives 4 snapshots");
}

// The shipped sweep files, with their base made absolute (the mutants live elsewhere).
std::vector<std::pair<std::string, json>> shipped_sweeps() {
  const fs::path dir = fs::path(AMOEBA_SOURCE_DIR) / "sweep" / "examples";
  std::vector<std::pair<std::string, json>> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    json doc = json::parse(read_text(e.path()));
    doc["base"] = (dir / doc["base"].get<std::string>()).lexically_normal().string();
    out.emplace_back(e.path().filename().string(), std::move(doc));
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

// Last letter changed: a one-letter typo of a declared key.
std::string typo(const std::string& key) {
  std::string t = key;
  t.back() = t.back() == 'x' ? 'y' : 'x';
  return t;
}

TEST(PlanCheck, EveryMutantOfAShippedSweepFileIsRefusedWithNothingWritten) {
  TempDir tmp;
  const auto sweeps = shipped_sweeps();
  ASSERT_GE(sweeps.size(), 9u);
  const fs::path examples = fs::path(AMOEBA_SOURCE_DIR) / "sweep" / "examples";
  for (const auto& [name, doc] : sweeps) {
    SCOPED_TRACE(name);
    // As shipped, each passes (Plan.EveryShippedSweepFileLoadsWithItsSize); its mutants do not.
    std::vector<std::pair<json, std::string>> mutants;
    for (const char* key : {"base", "axes"}) {  // a required key dropped
      json m = doc;
      m.erase(key);
      mutants.emplace_back(m, std::string("sweep.") + key + ": required value is missing");
    }
    {  // a required key of the scene dropped (null in `set` removes it)
      json m = doc;
      m["set"]["/output/snapshot_interval"] = nullptr;
      mutants.emplace_back(m, "sweep.set./output/snapshot_interval: at point ");
    }
    ASSERT_TRUE(doc["set"].is_object() && !doc["set"].empty());
    {  // a pointer of `set` renamed by one letter
      const std::string key = doc["set"].begin().key();
      json m = doc;
      m["set"].erase(key);
      m["set"][typo(key)] = doc["set"][key];
      mutants.emplace_back(m, typo(key) + " names no key of the scene (did you mean " + key + "?)");
    }
    for (const auto& [axis, values] : doc["axes"].items())
      if (axis[0] == '/') {  // an axis pointer renamed by one letter
        json m = doc;
        m["axes"].erase(axis);
        m["axes"][typo(axis)] = values;
        mutants.emplace_back(m, "sweep.axes." + typo(axis) + ": " + typo(axis) + " names no key");
        break;
      }
    {  // a number replaced by a string
      ASSERT_TRUE(doc["set"]["/time/end"].is_number());
      json m = doc;
      m["set"]["/time/end"] = doc["set"]["/time/end"].dump();
      mutants.emplace_back(m, "/time/end");
    }
    {  // time.end below what the classifier needs
      const json base = json::parse(read_text(doc["base"].get<std::string>()));
      const double interval = doc["set"].value("/output/snapshot_interval",
                                               base["output"]["snapshot_interval"].get<double>());
      json m = doc;
      m["set"]["/time/end"] = interval * static_cast<double>(amoeba::analysis::min_snapshots() - 2);
      mutants.emplace_back(m, "the classifier needs at least");
    }
    {  // base names a sweep file
      json m = doc;
      m["base"] = (examples / name).string();
      mutants.emplace_back(m, "sweep.base: is a sweep file");
    }
    for (const auto& [mutant, message] : mutants) {
      SCOPED_TRACE(mutant.dump());
      expect_sweep_refused(tmp.path, mutant, message, "mutant.json");
    }
  }
}

}  // namespace
