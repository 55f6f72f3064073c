#pragma once
// Scenes for engine tests: the shipped preliminary scene, patched per test with JSON merge patch.
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/amoeba_process.hpp"
#include "scene/scene.hpp"
#include "scene/simulation.hpp"

namespace amoeba::testing {

inline nlohmann::json preliminary_scene() {
  std::ifstream in(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes/preliminary.json");
  return nlohmann::json::parse(in);
}

inline nlohmann::json patched(nlohmann::json base, const nlohmann::json& patch) {
  base.merge_patch(patch);
  return base;
}

inline Scene scene_from(const nlohmann::json& j) {
  return load_scene(j, AMOEBA_SOURCE_DIR);
}

// The two totals every reaction and transport term conserves: s + a + c and in + c.
inline std::array<double, 2> conserved_totals(const State& s) {
  const double a = integral(s.C[kActivator], s.grid), c = integral(s.C[kComplex], s.grid),
               sub = integral(s.C[kSubstrate], s.grid), in = integral(s.C[kInhibitor], s.grid);
  return {sub + a + c, in + c};
}

// A fresh scratch directory under the test temp dir.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("amoeba-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_json(const std::filesystem::path& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(2);
  return path.string();
}

}  // namespace amoeba::testing
