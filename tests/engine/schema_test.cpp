// The scene's and the sweep file's JSON Schemas and README's effect table are generated from the
// declarations that the loaders read through: the committed copies must equal what
// `amoeba schema` prints now.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "common/amoeba_process.hpp"
#include "input/input_error.hpp"
#include "scene/scene_schema.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Schema, CommittedSchemaIsTheGeneratedOne) {
  const auto r = testing::run_amoeba({"schema"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(std::string(AMOEBA_SOURCE_DIR) + "/schemas/scene.schema.json"), r.out)
      << "regenerate it: build/amoeba schema > schemas/scene.schema.json";
}

TEST(Schema, CommittedSweepSchemaIsTheGeneratedOne) {
  const auto r = testing::run_amoeba({"schema", "--sweep"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(std::string(AMOEBA_SOURCE_DIR) + "/schemas/sweep.schema.json"), r.out)
      << "regenerate it: build/amoeba schema --sweep > schemas/sweep.schema.json";
}

TEST(Schema, ReadmeEffectTableIsTheGeneratedOne) {
  const auto r = testing::run_amoeba({"schema", "--effects-table"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string readme = read_text(std::string(AMOEBA_SOURCE_DIR) + "/README.md");
  const std::string begin = "<!-- effects table: amoeba schema --effects-table -->\n";
  const std::string end = "<!-- end of effects table -->";
  const auto a = readme.find(begin), b = readme.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(readme.substr(a + begin.size(), b - a - begin.size()), r.out);
}

// The loader takes its defaults from the same declarations the schema shows.
TEST(Schema, ResolvedDefaultsAreTheDeclaredOnes) {
  nlohmann::json j = testing::preliminary_scene();
  j.erase("mechanics");
  j["effects"]["reinit"] = nlohmann::json::object();
  j["effects"]["levelset"] = nlohmann::json::object();
  j["effects"]["prescribed_flow"] = {{"omega", 0.1}};
  Simulation sim(testing::scene_from(j));
  const nlohmann::json schema = scene_schema();
  const auto& mechanics = schema["properties"]["mechanics"]["properties"];
  ASSERT_FALSE(mechanics.empty());
  for (const auto& [key, option] : mechanics.items())
    EXPECT_EQ(sim.resolved()["mechanics"][key], option["default"]) << key;
  const auto& reinit = schema["properties"]["effects"]["properties"]["reinit"]["properties"];
  EXPECT_EQ(sim.resolved()["effects"]["reinit"]["every"], reinit["every"]["default"]);
  EXPECT_EQ(sim.resolved()["effects"]["reinit"]["steps"], reinit["steps"]["default"]);
  EXPECT_EQ(reinit["every"]["maximum"], 1000000);
}

TEST(Schema, AnOptionOutsideItsDeclaredRangeIsRefused) {
  nlohmann::json j = testing::preliminary_scene();
  j["effects"]["reinit"] = {{"every", 2000000}};
  j["effects"]["levelset"] = nlohmann::json::object();
  j["effects"]["prescribed_flow"] = {{"omega", 0.1}};
  try {
    Simulation sim(testing::scene_from(j));
    FAIL() << "accepted reinit.every = 2000000";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.effects.reinit.every: must be in [1, 1000000]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace amoeba
