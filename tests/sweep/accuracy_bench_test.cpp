// `amoeba bench accuracy`: the study's design (every rung a distinct run unless it restates the
// default, run lengths on the default runs) and, end to end on the --quick study, a report with
// every column and both figures, a rerun that runs nothing, and bad arguments refused.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "helpers.hpp"
#include "sweep/study/accuracy_cases.hpp"

namespace sweep_test {
namespace {

namespace acc = amoeba::sweep::accuracy;

json motile() {
  return json::parse(std::ifstream(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes/motile.json"));
}

// A stand-in for the engine's preset expansion: the default preset's tolerance is 1e-3.
json expand(const json& scene) {
  json s = scene;
  if (!s["time"].contains("tolerance")) s["time"]["tolerance"] = 1e-3;
  return s;
}

TEST(AccuracyStudy, EveryRungIsOneRunAndRestatingTheDefaultIsTheDefaultRun) {
  const acc::Study st = acc::make_study(motile(), false, expand);
  const auto cases = acc::cases(st);
  std::set<std::string> ids;
  for (const auto& c : cases) EXPECT_TRUE(ids.insert(c.id).second) << "duplicate case " << c.id;
  EXPECT_GE(st.scenes.size(), 12u);
  // Every class the study names is in the validation set.
  std::set<std::string> scene_ids;
  for (const auto& s : st.scenes) scene_ids.insert(s.id);
  for (const auto& g : st.groups)
    for (const auto& id : g.scenes) EXPECT_TRUE(scene_ids.count(id)) << g.id << ": " << id;

  const acc::ValidationScene& persistent = acc::find_scene(st, "persistent");
  const acc::Choice restated{"tolerance 3e-4", 3e-4, {{"/time/tolerance", 3e-4}}};
  const acc::Choice finer{"tolerance 1e-4", 1e-4, {{"/time/tolerance", 1e-4}}};
  const acc::Choice none{"default", 0, json::object()};
  const auto base = acc::locate(st, persistent, none);
  EXPECT_EQ(acc::locate(st, persistent, restated).case_id, base.case_id);
  EXPECT_NE(acc::locate(st, persistent, finer).case_id, base.case_id);
  EXPECT_DOUBLE_EQ(base.until, st.classify_at);

  // The default runs last the longest run length and are analysed at every one of them.
  const auto it = std::find_if(cases.begin(), cases.end(),
                               [&](const acc::Case& c) { return c.id == base.case_id; });
  ASSERT_NE(it, cases.end());
  EXPECT_DOUBLE_EQ(it->end, 2000);
  EXPECT_EQ(it->until, (std::vector<double>{200, 500, 1000, 2000}));
  EXPECT_EQ(it->priority, 0);
  // A choice about an effect the scene lacks leaves the frozen scene unchanged.
  const acc::ValidationScene& frozen = acc::find_scene(st, "frozen_rotation");
  const acc::Choice flow{"flow transient", 1, {{"/effects/flow/model", "transient"}}};
  EXPECT_EQ(acc::apply_choice(frozen, flow), frozen.scene);

  // The ladders vary one choice from a base named explicitly (N = 48), so they measure the same
  // runs whatever the presets become; a preset rung lets its preset choose those settings.
  EXPECT_EQ(persistent.scene["domain"]["N"], 48);
  EXPECT_EQ(persistent.scene["time"]["tolerance"], 3e-4);
  const auto preset_group = std::find_if(st.groups.begin(), st.groups.end(),
                                         [](const acc::Group& g) { return g.id == "preset"; });
  ASSERT_NE(preset_group, st.groups.end());
  ASSERT_EQ(preset_group->ladder.size(), 3u);
  for (const auto& c : preset_group->ladder) {
    const json s = acc::apply_choice(persistent, c);
    EXPECT_FALSE(s["domain"].contains("N")) << c.label;
    EXPECT_FALSE(s["time"].contains("tolerance")) << c.label;
    EXPECT_FALSE(s["effects"]["diffusion"].contains("scheme")) << c.label;
    EXPECT_EQ(s["preset"], c.set["/preset"]) << c.label;
  }
}

TEST(AccuracyBench, QuickStudyWritesEveryColumnAndBothFiguresAndResumes) {
  TempDir tmp;
  const fs::path md = tmp.path / "acc.md";
  // Run outside the checkout: the report goes where --out says, the projected sweep is the file
  // named.
  const std::string readme_sweep = std::string(AMOEBA_SOURCE_DIR) + "/sweep/examples/default.json";
  const std::vector<std::string> args{"bench",     "accuracy",  "--quick",   "--out",
                                      md.string(), "--project", readme_sweep};
  const Result r = run_amoeba(args, tmp.path);
  ASSERT_FALSE(r.signaled);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = read_text(md);
  for (const char* column :
       {"| scene | rung | status | class | margin | shape | RD period s | err | speed um/s | err "
        "| elongation | err | circle period s | turning radius um | mass drift | CPU s / sim s "
        "| steps |",
        "| preset | eps/h | integrator | tolerance | cytosol | reinit every | classes = "
        "reference | speed err | RD period err | CPU s / sim s | default, h |",
        "| scene | what | reference class (from) | margin | shape | RD pattern |",
        "| N | motile "
        "| frozen |"})
    EXPECT_NE(text.find(column), std::string::npos) << column;
  for (const char* section :
       {"## preset:", "## tolerance:", "## grid:", "## grid_eps_h:", "## box:", "## reinit:",
        "## flow:", "## integration:", "## Run length", "## Presets", "## Cost against grid size"})
    EXPECT_NE(text.find(section), std::string::npos) << section;
  // Every quick case ran: no table cell or class list says otherwise.
  EXPECT_EQ(text.find("| not run |"), std::string::npos);
  EXPECT_EQ(text.find("(not run)"), std::string::npos);
  EXPECT_NE(text.find("20 of 20 cases finished"), std::string::npos);
  // The quick runs last 16 s: the kC 0.04 runner moves about 8 um, less than a cell diameter,
  // so its path fits within the cell's outline and the footprint rule (classifier version 6)
  // calls it stationary; the literal rule (versions 3 and 5) called it a persistent runner.
  EXPECT_NE(text.find("| persistent | preset default | finished | stationary |"),
            std::string::npos);
  EXPECT_EQ(text.find("persistent_runner"), std::string::npos);
  EXPECT_NE(text.find("speed: observed order"), std::string::npos);
  EXPECT_NE(text.find("the sweep `default` (18 points, 18000 simulated seconds in all)"),
            std::string::npos);
  for (const char* png : {"acc.png", "acc-scaling.png"}) {
    ASSERT_TRUE(fs::exists(tmp.path / png)) << png;
    EXPECT_GT(fs::file_size(tmp.path / png), 10000u) << png;
  }
  // Every case is kept: a second invocation runs nothing and writes the same tables.
  const Result again = run_amoeba(args, tmp.path);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find(" 0 to run"), std::string::npos) << again.err;
  EXPECT_EQ(read_text(md), text);
}

TEST(AccuracyBench, BadArgumentsAreRefusedInOneLine) {
  TempDir tmp;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"bench"},
        {"bench", "speed"},
        {"bench", "accuracy", "--jobs", "0"},
        {"bench", "accuracy", "--out", (tmp.path / "x.txt").string()},
        {"bench", "accuracy", "--out", (tmp.path / "missing" / "x.md").string()},
        {"bench", "accuracy", "--frobnicate"},
        {"bench", "accuracy", "--quick"},
        {"bench", "accuracy", "--out", (tmp.path / "x.md").string(), "--project",
         (tmp.path / "x.md").string()}}) {
    const Result r = run_amoeba(args, tmp.path);
    EXPECT_EQ(r.code, 2) << args.back();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(tmp.path / "x.runs"));  // nothing written before the checks
  EXPECT_FALSE(fs::exists(tmp.path / "x.md"));
}

}  // namespace
}  // namespace sweep_test
