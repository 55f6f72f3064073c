// Reactions: the two conserved totals stay exact, and without diffusion every cell follows the
// ODE of the rates, checked against an independent RK4 integration.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "scene_fixture.hpp"

namespace amoeba {
namespace {

using testing::patched;
using testing::preliminary_scene;
using testing::scene_from;

TEST(Reactions, ConservedTotalsStayExactOverALongCoupledRun) {
  auto j = patched(preliminary_scene(),
                   {{"domain", {{"N", 32}}}, {"initial", {{"perturbation", {{"noise", 0.1}}}}}});
  Simulation sim(scene_from(j));
  auto totals = [&] { return testing::conserved_totals(sim.state()); };
  const auto before = totals();
  double t = 0;
  while (t < 100) {
    const double dt = sim.next_dt(100);
    sim.step(dt);
    t += dt;
  }
  const auto after = totals();
  EXPECT_NEAR(after[0] / before[0], 1.0, 1e-12);
  EXPECT_NEAR(after[1] / before[1], 1.0, 1e-12);
}

// The model's reaction rates, written out independently of the engine.
std::array<double, 4> rates(const std::array<double, 4>& y, double wm, const Reactions& k) {
  const double a = y[0], c = y[1], s = y[2], in = y[3];
  const double G = s * (1 - a / k.a_max) * (k.k1 * wm + k.k11 * a + k.k12 * c);
  const double F = k.k2 * a * in, B = k.k3 * c;
  return {G - F, F - B, B - G, B - F};
}

TEST(Reactions, WellMixedLimitMatchesIndependentRk4) {
  auto j = patched(
      preliminary_scene(),
      {{"domain", {{"N", 16}}}, {"effects", {{"diffusion", nullptr}}}, {"time", {{"dt", 1e-3}}}});
  j["domain"]["L"] = 8.0;
  j["cell"]["R0"] = 2.5;
  j["eps"] = 1.0;
  const Scene scene = scene_from(j);
  Simulation sim(scene);
  const State& s = sim.state();
  const int probe = static_cast<int>(s.grid.index(8, 3));  // a cell in the cortex
  const double wm = s.geometry.weight_cortex()[probe];
  std::array<double, 4> y{s.C[kActivator][probe], s.C[kComplex][probe], s.C[kSubstrate][probe],
                          s.C[kInhibitor][probe]};
  ASSERT_GT(wm, 0.05);
  const double T = 20, h = 1e-4;
  for (int n = 0; n < static_cast<int>(T / h); ++n) {
    auto add = [](std::array<double, 4> a, const std::array<double, 4>& b, double f) {
      for (int i = 0; i < 4; ++i) a[i] += f * b[i];
      return a;
    };
    const auto k1 = rates(y, wm, scene.reactions),
               k2 = rates(add(y, k1, h / 2), wm, scene.reactions),
               k3 = rates(add(y, k2, h / 2), wm, scene.reactions),
               k4 = rates(add(y, k3, h), wm, scene.reactions);
    for (int i = 0; i < 4; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  for (int n = 0; n < static_cast<int>(T / 1e-3); ++n) sim.step(1e-3);
  // Forward Euler at dt = 1e-3 against RK4 at 1e-4: first-order agreement.
  for (int k = 0; k < kSpecies; ++k)
    EXPECT_NEAR(s.C[k][probe], y[k], 2e-3 * std::max(1.0, std::abs(y[k]))) << kSpeciesNames[k];
}

}  // namespace
}  // namespace amoeba
