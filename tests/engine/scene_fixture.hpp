#pragma once
// Scenes for engine tests: the shipped preliminary scene, patched per test with JSON merge patch.
#include <nlohmann/json.hpp>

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

inline Scene scene_from(const nlohmann::json& j) { return load_scene(j, AMOEBA_SOURCE_DIR); }

// A fresh scratch directory under the test temp dir.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("amoeba-test-" + name + "-" +
                                                             std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_json(const std::filesystem::path& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(2);
  return path.string();
}

}  // namespace amoeba::testing
