// The registry's order is the call order within every stage, and providers come before the
// effects that use what they publish at construction. Effects register themselves: the
// registry holds exactly the effects whose files are in engine/effects/, each under its file's
// name, with unique ranks; hooks carry the name of the effect that attached them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "effects/effect.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

std::size_t place(const std::string& name) {
  const auto& r = effect_registry();
  const auto it = std::find_if(r.begin(), r.end(), [&](const auto& e) { return e.name == name; });
  EXPECT_NE(it, r.end()) << name;
  return static_cast<std::size_t>(it - r.begin());
}

TEST(Registry, ProvidersComeBeforeTheEffectsThatUseThem) {
  for (const EffectEntry& user : effect_registry())
    for (Capability c : user.uses)
      for (const EffectEntry& provider : effect_registry())
        if (std::count(provider.provides.begin(), provider.provides.end(), c)) {
          EXPECT_LT(place(provider.name), place(user.name))
              << provider.name << " provides " << describe(c) << " to " << user.name;
        }
}

TEST(Registry, ShapeStageTransportsBeforeItReinitialises) {
  nlohmann::json j = testing::preliminary_scene();
  j["effects"] = {{"reinit", nlohmann::json::object()},
                  {"levelset", nlohmann::json::object()},
                  {"prescribed_flow", {{"omega", 0.1}}}};
  Simulation sim(testing::scene_from(j));
  const auto names = sim.schedule().names();
  ASSERT_TRUE(names.count("shape"));
  EXPECT_EQ(names.at("shape"), (std::vector<std::string>{"levelset", "reinit"}));
}

TEST(Registry, EveryEffectIsNamedOnce) {
  std::vector<std::string> names;
  for (const auto& e : effect_registry()) names.push_back(e.name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
}

TEST(Registry, EveryRankIsUniqueAndTheListIsInRankOrder) {
  std::set<int> ranks;
  int last = -1;
  for (const auto& e : effect_registry()) {
    EXPECT_TRUE(ranks.insert(e.rank).second) << e.name << " shares rank " << e.rank;
    EXPECT_GT(e.rank, last) << e.name;
    last = e.rank;
  }
}

TEST(Registry, HoldsExactlyTheEffectsWhoseFilesAreInTheEffectsFolder) {
  // Every file of engine/effects/ but the registry's own machinery is one effect, named as its
  // file: the registry is made from the files, with no list to keep beside them.
  const std::set<std::string> machinery{"registry", "schedule"};
  std::set<std::string> files, registered;
  for (const auto& f :
       std::filesystem::directory_iterator(std::string(AMOEBA_SOURCE_DIR) + "/engine/effects"))
    if (f.path().extension() == ".cpp" && !machinery.count(f.path().stem().string()))
      files.insert(f.path().stem().string());
  for (const auto& e : effect_registry()) {
    registered.insert(e.name);
    EXPECT_TRUE(e.make) << e.name;
    ASSERT_TRUE(e.options()) << e.name;
    EXPECT_EQ(e.options()->doc(), e.description) << e.name;
    EXPECT_FALSE(e.description.empty()) << e.name;
  }
  EXPECT_EQ(files, registered);
  EXPECT_EQ(registered.size(), effect_registry().size());
}

TEST(Registry, HooksAreNamedAfterTheEffectThatAttachedThem) {
  std::ifstream in(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes/both.json");
  Simulation sim(testing::scene_from(nlohmann::json::parse(in)));
  const auto names = sim.schedule().names();
  std::set<std::string> enabled;
  for (const auto& item : sim.scene().effects.items()) enabled.insert(item.key());
  for (const auto& [stage, effects] : names)
    for (const auto& e : effects) EXPECT_TRUE(enabled.count(e)) << stage << ": '" << e << "'";
  EXPECT_EQ(names.at("normal_force"), (std::vector<std::string>{"area", "protrusion", "tension"}));
  EXPECT_EQ(names.at("force"), (std::vector<std::string>{"marangoni"}));
}

}  // namespace
}  // namespace amoeba
