// Effects cost nothing when off: a frozen scene builds no flow solver and no FFT plan, an
// inactive coupling joins no stage and never evaluates.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/fft.hpp"
#include "motile_fixture.hpp"
#include "scene/reader.hpp"

namespace amoeba {
namespace {

using test::motile_scene;

bool in_any_stage(const Simulation& sim, const std::string& effect) {
  for (const auto& [stage, names] : sim.schedule().names())
    if (std::find(names.begin(), names.end(), effect) != names.end()) return true;
  return false;
}

nlohmann::json small(nlohmann::json patch) {
  patch["domain"] = {{"L", 16.0}, {"N", 32}};
  return patch;
}

TEST(EffectCost, FrozenShapeCreatesNoFlowSolverNoPlanAndNoRecomputation) {
  nlohmann::json patch = small({});
  for (const char* name : {"advection", "levelset", "reinit", "flow", "tension", "marangoni",
                           "protrusion", "area", "drag", "comoving"})
    patch["effects"][name] = nullptr;
  const long plans = Fft2d::plans_created();
  Simulation sim(motile_scene(patch));
  sim.step(sim.next_dt(1.0));
  const long geometry_work = sim.state().geometry.recomputations();
  for (int n = 0; n < 20; ++n) sim.step(sim.next_dt(1.0));
  EXPECT_EQ(Fft2d::plans_created(), plans);
  EXPECT_FALSE(sim.state().has_velocity());
  EXPECT_TRUE(sim.schedule().flow.empty());
  EXPECT_TRUE(sim.schedule().force.empty());
  EXPECT_TRUE(sim.schedule().shape.empty());
  EXPECT_EQ(sim.state().geometry.recomputations(), geometry_work);
}

TEST(EffectCost, FlowMakesOneSolverWithOnePairOfPlansAndOneSolvePerStep) {
  const long plans = Fft2d::plans_created();
  Simulation sim(motile_scene(small({})));
  EXPECT_EQ(Fft2d::plans_created() - plans, 2);
  for (int n = 0; n < 7; ++n) sim.step(sim.next_dt(1.0));
  EXPECT_EQ(Fft2d::plans_created() - plans, 2);
  EXPECT_EQ(sim.effect_stats()["flow"]["solves"], 7);
}

TEST(EffectCost, ZeroKSigmaNeverEvaluatesMarangoni) {
  for (double k_sigma : {0.0, 0.03}) {
    Simulation sim(motile_scene(small({{"mechanics", {{"k_sigma", k_sigma}}}})));
    for (int n = 0; n < 5; ++n) sim.step(sim.next_dt(1.0));
    EXPECT_EQ(in_any_stage(sim, "marangoni"), k_sigma != 0);
    EXPECT_EQ(sim.effect_stats()["marangoni"]["evaluations"], k_sigma != 0 ? 5 : 0);
  }
}

TEST(EffectCost, ZeroCouplingsJoinNoStage) {
  Simulation sim(motile_scene(small({{"mechanics", {{"kC", 0.0}, {"alpha", 0.0}}}})));
  EXPECT_FALSE(in_any_stage(sim, "protrusion"));
  EXPECT_FALSE(in_any_stage(sim, "area"));
  EXPECT_FALSE(in_any_stage(sim, "drag"));  // drag lives in the flow solver's symbol
  EXPECT_TRUE(in_any_stage(sim, "tension"));
}

TEST(EffectCost, InvalidMotileOptionsAreRejectedByName) {
  auto message = [](const nlohmann::json& patch) {
    try {
      Simulation sim(motile_scene(small(patch)));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{"effects", {{"reinit", {{"dtau", 1.0}}}}}}).find("scene.effects.reinit.dtau"),
            std::string::npos);
  EXPECT_NE(
      message({{"effects", {{"flow", {{"model", "euler"}}}}}}).find("scene.effects.flow.model"),
      std::string::npos);
  EXPECT_NE(message({{"effects", {{"flow", {{"solver", "x"}}}}}}).find("solver"),
            std::string::npos);
  // Without flow, the first effect in registry order that needs what it provided is named.
  EXPECT_NE(
      message({{"effects", {{"flow", nullptr}}}}).find("scene.effects.advection: needs a velocity"),
      std::string::npos);
}

}  // namespace
}  // namespace amoeba
