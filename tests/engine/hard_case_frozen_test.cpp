// Hard case, frozen cell: 1000 simulated seconds at N = 64 with forward Euler at the largest
// step its limits allow (the paper's scheme). Nothing may go non-finite and both conserved
// totals must hold; if the solver stops it must do so with a named reason, never silently.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixture.hpp"

namespace amoeba {
namespace {

TEST(HardCaseFrozen, ThousandSecondsAtN64StayFiniteAndConserveMass) {
  const nlohmann::json j = testing::patched(testing::preliminary_scene(),
                                            {{"effects", {{"diffusion", {{"scheme", "explicit"}}}}},
                                             {"initial", {{"perturbation", {{"noise", 0.05}}}}},
                                             {"time", {{"end", 1000.0}}}});
  Simulation sim(testing::scene_from(j));
  State& s = sim.state();
  auto conserved = [&] { return testing::conserved_totals(s); };
  const auto before = conserved();
  std::string stopped;
  try {
    while (s.t < 1000.0 * (1 - 1e-12)) sim.step(sim.next_dt(1000.0));
  } catch (const Instability& e) {
    stopped = e.what();
  }
  if (!stopped.empty()) {
    // A stop is acceptable only with a reason naming the effect or check responsible.
    EXPECT_TRUE(stopped.rfind("health:", 0) == 0 || stopped.rfind("time:", 0) == 0 ||
                stopped.rfind("diffusion:", 0) == 0)
        << stopped;
    GTEST_FAIL() << "the frozen preliminary scene must run 1000 s: " << stopped;
  }
  for (int k = 0; k < kSpecies; ++k)
    for (std::size_t i = 0; i < s.C[k].size(); ++i) ASSERT_TRUE(std::isfinite(s.C[k][i]));
  const auto after = conserved();
  EXPECT_NEAR(after[0] / before[0], 1.0, 1e-11);
  EXPECT_NEAR(after[1] / before[1], 1.0, 1e-11);
  EXPECT_NEAR(s.t, 1000.0, 1e-9);
}

}  // namespace
}  // namespace amoeba
