// The registry's order is the call order within every stage, and providers come before the
// effects that use what they publish at construction.
#include <gtest/gtest.h>

#include <algorithm>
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

}  // namespace
}  // namespace amoeba
