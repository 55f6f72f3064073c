// Accuracy presets: each resolves to the settings README's preset table documents (the
// resolved scene records them and the preset's name), an explicit setting wins over its
// preset, and a bad name is refused by key and rule.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scene/preset.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

const std::string kScenes = std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes";

nlohmann::json motile_with(const std::string& preset) {
  nlohmann::json j = nlohmann::json::parse(std::ifstream(kScenes + "/motile.json"));
  j["preset"] = preset;
  return j;
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" `"), e = s.find_last_not_of(" `");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// README's row of a preset: | `name` | eps/h | integrator | tolerance | scheme | every | ... |
std::vector<std::string> readme_row(const std::string& name) {
  std::ifstream in(std::string(AMOEBA_SOURCE_DIR) + "/README.md");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `" + name + "` |", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string cell; std::getline(ss, cell, '|');) cells.push_back(trim(cell));
    return cells;
  }
  return {};
}

TEST(Preset, EachResolvesToTheDocumentedSettings) {
  ASSERT_EQ(preset_names(), (std::vector<std::string>{"fast", "default", "accurate"}));
  for (const Preset& p : presets()) {
    SCOPED_TRACE(p.name);
    const auto row = readme_row(p.name);
    ASSERT_GE(row.size(), 6u) << "README has no preset table row for " << p.name;
    EXPECT_DOUBLE_EQ(std::stod(row[1]), p.cells_per_eps);
    EXPECT_EQ(row[2], p.integrator);
    EXPECT_DOUBLE_EQ(std::stod(row[3]), p.tolerance);
    EXPECT_EQ(row[4], p.cytosol_scheme);
    EXPECT_EQ(std::stoi(row[5]), p.reinit_every);

    const Scene s = load_scene(motile_with(p.name), kScenes);
    const auto& r = s.resolved;
    EXPECT_EQ(r["preset"], p.name);
    const int N = preset_grid_size(p, 16.0, 1.0);
    EXPECT_EQ(N, static_cast<int>(16.0 * p.cells_per_eps));  // L = 16, eps = 1: exact
    EXPECT_EQ(r["domain"]["N"], N);
    EXPECT_EQ(s.grid.N, N);
    EXPECT_EQ(r["time"]["integrator"], p.integrator);
    EXPECT_DOUBLE_EQ(r["time"]["tolerance"].get<double>(), p.tolerance);
    EXPECT_DOUBLE_EQ(s.time.tolerance, p.tolerance);
    EXPECT_EQ(r["effects"]["diffusion"]["scheme"], p.cytosol_scheme);
    EXPECT_EQ(r["effects"]["reinit"]["every"], p.reinit_every);
  }
}

TEST(Preset, GridSizeFollowsTheBoxAndStaysEven) {
  const Preset& d = presets()[1];
  EXPECT_EQ(preset_grid_size(d, 24.0, 1.0), static_cast<int>(24 * d.cells_per_eps));
  for (double L : {10.0, 15.3, 16.7, 33.0}) EXPECT_EQ(preset_grid_size(d, L, 1.0) % 2, 0) << L;
}

TEST(Preset, AnExplicitSettingWinsOverItsPreset) {
  nlohmann::json j = motile_with("accurate");
  j["time"]["tolerance"] = 5e-4;
  j["domain"]["N"] = 40;
  j["effects"]["reinit"]["every"] = 7;
  const Scene s = load_scene(j, kScenes);
  EXPECT_DOUBLE_EQ(s.time.tolerance, 5e-4);
  EXPECT_EQ(s.grid.N, 40);
  EXPECT_EQ(s.resolved["effects"]["reinit"]["every"], 7);
  // The preset's other settings still apply.
  EXPECT_EQ(s.resolved["effects"]["diffusion"]["scheme"], presets()[2].cytosol_scheme);
  EXPECT_EQ(s.resolved["preset"], "accurate");
}

TEST(Preset, DoesNotSwitchOnEffects) {
  nlohmann::json j = motile_with("fast");
  j["effects"] = {{"diffusion", nlohmann::json::object()}, {"reactions", nlohmann::json::object()}};
  const Scene s = load_scene(j, kScenes);
  EXPECT_FALSE(s.resolved["effects"].contains("reinit"));
  EXPECT_EQ(s.resolved["effects"].size(), 2u);
}

TEST(Preset, ABadNameIsRefusedByKeyAndRule) {
  for (const nlohmann::json& bad : {nlohmann::json("fastest"), nlohmann::json(3),
                                    nlohmann::json(nullptr), nlohmann::json::array()}) {
    nlohmann::json j = motile_with("default");
    j["preset"] = bad;
    try {
      load_scene(j, kScenes);
      ADD_FAILURE() << "accepted preset " << bad.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("scene.preset: ", 0), 0u) << e.what();
    }
  }
}

TEST(Preset, WithoutOneTheGridSizeIsRequired) {
  nlohmann::json j = motile_with("default");
  j.erase("preset");
  try {
    load_scene(j, kScenes);
    ADD_FAILURE() << "a scene without preset and without domain.N was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("scene.domain.N: ", 0), 0u) << e.what();
  }
  j["domain"]["N"] = 48;
  EXPECT_FALSE(load_scene(j, kScenes).resolved.contains("preset"));
}

}  // namespace
}  // namespace amoeba
