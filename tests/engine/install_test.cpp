// `cmake --install` into a fresh prefix gives an `amoeba` that works from any directory: it
// finds the stored profiles under PREFIX/share/amoeba, not in the tree it was built from.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/amoeba_process.hpp"
#include "io/h5.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;

TEST(Install, InstalledBinaryRunsASceneFromAnotherDirectory) {
  const fs::path dir = testing::scratch_dir("install");
  const fs::path prefix = dir / "prefix", elsewhere = dir / "elsewhere";
  fs::create_directories(elsewhere);
  testing::ProcessOptions cmake;
  cmake.binary = AMOEBA_CMAKE;
  const auto install =
      testing::run_amoeba({"--install", AMOEBA_BUILD_DIR, "--prefix", prefix.string()}, cmake);
  ASSERT_EQ(install.exit_code, 0) << install.output;
  ASSERT_TRUE(fs::exists(prefix / "bin" / "amoeba"));
  ASSERT_TRUE(fs::exists(prefix / "share" / "amoeba" / "profiles" / "polarisation.h5"));
  ASSERT_TRUE(fs::exists(prefix / "share" / "amoeba" / "scenes" / "profile_rotation.json"));

  testing::ProcessOptions installed;
  installed.binary = (prefix / "bin" / "amoeba").string();
  installed.cwd = elsewhere;
  // A small frozen cell started from a stored profile, named relative to the working directory.
  nlohmann::json scene = testing::patched(
      testing::preliminary_scene(),
      {{"domain", {{"N", 32}}},
       {"initial", {{"levels", nullptr}, {"perturbation", nullptr}, {"profile", "polarisation"}}},
       {"time", {{"end", 1.0}}},
       {"output",
        {{"snapshot_interval", 0.5}, {"series_interval", 0.1}, {"checkpoint_interval", 1.0}}}});
  testing::write_json(elsewhere / "scene.json", scene);
  const auto run = testing::run_amoeba({"run", "scene.json", "--out", "out", "--quiet"}, installed);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(elsewhere / "out" / "run.h5"));
  // --version names the build as the run file does.
  const auto version = testing::run_amoeba({"--version"}, installed);
  ASSERT_EQ(version.exit_code, 0) << version.err;
  auto file = h5::open_file((elsewhere / "out" / "run.h5").string(), h5::Mode::read);
  const std::string engine_version = h5::read_attr_string(file.get(), "engine_version");
  const std::string first = version.out.substr(0, version.out.find('\n'));
  const std::string flags = version.out.substr(first.size() + 1);
  EXPECT_EQ(first + " (" + flags.substr(0, flags.find('\n')) + ")", "amoeba " + engine_version);

  // The profiles it looks in are the installed ones.
  scene["initial"]["profile"] = "no_such_profile";
  testing::write_json(elsewhere / "missing.json", scene);
  const auto missing = testing::run_amoeba({"run", "missing.json", "--out", "out2"}, installed);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find((prefix / "share" / "amoeba" / "profiles").string()),
            std::string::npos)
      << missing.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace amoeba
