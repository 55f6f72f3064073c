// Bad scenes: each gives exit code 2, one line naming the key path and the rule, and writes
// nothing. Every shipped scene validates against the JSON Schema and loads.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "scene_fixture.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::preliminary_scene;

struct BadScene {
  const char* name;
  std::function<void(json&)> edit;
  const char* message;  // must appear in the single line printed
};

const BadScene kBadScenes[] = {
    {"wrong_type", [](json& j) { j["domain"]["L"] = "sixteen"; },
     "scene.domain.L: must be a number, got \"sixteen\""},
    {"missing_key", [](json& j) { j["species"]["s"].erase("D"); },
     "scene.species.s.D: required number is missing"},
    {"unknown_key", [](json& j) { j["cell"]["radius"] = 5; }, "scene.cell.radius: unknown key"},
    {"unknown_top_key", [](json& j) { j["colour"] = "red"; }, "scene.colour: unknown key"},
    {"unknown_effect", [](json& j) { j["effects"]["teleport"] = json::object(); },
     "scene.effects.teleport: unknown effect"},
    {"unknown_effect_option", [](json& j) { j["effects"]["diffusion"]["order"] = 4; },
     "scene.effects.diffusion.order: unknown key"},
    {"bad_scheme", [](json& j) { j["effects"]["diffusion"]["scheme"] = "magic"; },
     "scene.effects.diffusion.scheme: must be one of explicit, stabilised, implicit"},
    {"negative_D", [](json& j) { j["species"]["a"]["D"] = -1; },
     "scene.species.a.D: must be > 0, got -1"},
    {"zero_N", [](json& j) { j["domain"]["N"] = 0; }, "scene.domain.N: must be in [1, 4096], got 0"},
    {"negative_N", [](json& j) { j["domain"]["N"] = -64; },
     "scene.domain.N: must be in [1, 4096], got -64"},
    {"eps_below_2h", [](json& j) { j["eps"] = 0.3; }, "scene.eps: must be >= 2 h"},
    {"unreadable_initial_file",
     [](json& j) { j["initial"] = {{"file", "/nonexistent/run.h5"}}; },
     "scene.initial.file: cannot read '/nonexistent/run.h5'"},
    {"unknown_profile", [](json& j) { j["initial"] = {{"profile", "no_such_profile"}}; },
     "scene.initial.profile: no profile named \"no_such_profile\""},
    {"two_initial_kinds", [](json& j) { j["initial"]["file"] = "x.h5"; },
     "exactly one of levels, file, profile"},
    {"negative_rate", [](json& j) { j["reactions"]["k2"] = -0.5; },
     "scene.reactions.k2: must be >= 0, got -0.5"},
    {"dt_above_limit", [](json& j) { j["time"]["dt"] = 0.5; },
     "scene.time.dt: 0.5 s exceeds the stability limit"},
    {"advection_without_flow", [](json& j) { j["effects"]["advection"] = json::object(); },
     "scene.effects.advection: needs a velocity"},
};

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, ExitsTwoWithOneLineNamingKeyAndRuleAndWritesNothing) {
  const BadScene& bad = GetParam();
  const fs::path dir = testing::scratch_dir(std::string("bad-") + bad.name);
  json j = preliminary_scene();
  bad.edit(j);
  const std::string scene = testing::write_json(dir / "scene.json", j);
  const fs::path out = dir / "out";
  const auto r = testing::run_amoeba("run " + scene + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.message), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Table, BadSceneTest, ::testing::ValuesIn(kBadScenes),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(SceneFiles, InvalidJsonIsBadInput) {
  const fs::path dir = testing::scratch_dir("badjson");
  std::ofstream(dir / "scene.json") << "{\"domain\": {";
  const auto r = testing::run_amoeba("run " + (dir / "scene.json").string() + " --out " +
                                     (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("not valid JSON"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(SceneFiles, ShippedScenesValidateAgainstTheSchema) {
  const std::string src = AMOEBA_SOURCE_DIR;
  std::string files;
  for (const auto& e : fs::directory_iterator(src + "/engine/scenes"))
    if (e.path().extension() == ".json") files += " " + e.path().string();
  ASSERT_FALSE(files.empty());
  const std::string cmd = "/usr/bin/python3 " + src + "/tests/engine/validate_scenes.py " + src +
                          "/schemas/scene.schema.json" + files + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[1024];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  EXPECT_EQ(::pclose(pipe), 0) << output;
}

TEST(SceneFiles, ShippedScenesLoad) {
  for (const auto& e : fs::directory_iterator(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes")) {
    if (e.path().extension() != ".json") continue;
    EXPECT_NO_THROW(load_scene_file(e.path().string())) << e.path();
  }
}

TEST(SceneFiles, ResolvedSceneFillsDefaultsAndReloadsToTheSameScene) {
  Simulation sim(testing::scene_from(preliminary_scene()));
  const json& resolved = sim.resolved();
  EXPECT_EQ(resolved["mechanics"]["sigma0"], 1.0);
  EXPECT_EQ(resolved["time"]["safety"], 0.8);
  EXPECT_EQ(resolved["effects"]["diffusion"]["scheme"], "explicit");
  Simulation again(testing::scene_from(resolved));
  EXPECT_EQ(again.resolved(), resolved);
}

}  // namespace
}  // namespace amoeba
