// Chemotaxis: the cue scales k1 by 1 + g d exactly (each cell follows the ODE with that rate,
// checked against an independent RK4 on either side of the cell), both conserved totals stay
// exact, a zero cue is the scene without the effect bit for bit, activation is biased up the cue
// in the direction given, and the scenes it cannot run are refused by name.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "input/input_error.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

using testing::patched;
using testing::preliminary_scene;
using testing::scene_from;

// A small frozen cell with the cue; `g` in 1/um, `angle` in rad.
nlohmann::json cued(double g, double angle, int N = 32) {
  auto j = patched(
      preliminary_scene(),
      {{"domain", {{"N", N}}},
       {"initial", {{"perturbation", nullptr}}},  // a symmetric start
       {"effects",
        {{"comoving", nlohmann::json::object()}, {"chemotaxis", {{"g", g}, {"angle", angle}}}}}});
  return j;
}

// The model's reaction rates with basal rate k1 (1 + g d), written out independently.
std::array<double, 4> rates(const std::array<double, 4>& y, double wm, const Reactions& k,
                            double cue) {
  const double a = y[0], c = y[1], s = y[2], in = y[3];
  const double G = s * (1 - a / k.a_max) * (k.k1 * cue * wm + k.k11 * a + k.k12 * c);
  const double F = k.k2 * a * in, B = k.k3 * c;
  return {G - F, F - B, B - G, B - F};
}

TEST(Chemotaxis, EachCellFollowsTheRatesWithK1ScaledByTheCue) {
  const double g = 0.1;
  auto j =
      patched(cued(g, 0.0, 16), {{"effects", {{"diffusion", nullptr}}}, {"time", {{"dt", 1e-3}}}});
  j["domain"]["L"] = 8.0;
  j["cell"]["R0"] = 2.5;
  const Scene scene = scene_from(j);
  Simulation sim(scene);
  const State& s = sim.state();
  // Two cortex cells on the x axis through the centre: down (d = -2.25 um) and up the cue.
  const std::array<int, 2> probes{static_cast<int>(s.grid.index(3, 8)),
                                  static_cast<int>(s.grid.index(12, 8))};
  std::array<std::array<double, 4>, 2> y;
  std::array<double, 2> wm, cue;
  for (int p = 0; p < 2; ++p) {
    const int i = probes[p];
    wm[p] = s.geometry.weight_cortex()[i];
    ASSERT_GT(wm[p], 0.05);
    cue[p] = 1 + g * (s.grid.x(p == 0 ? 3 : 12) - 4.0);
    y[p] = {s.C[kActivator][i], s.C[kComplex][i], s.C[kSubstrate][i], s.C[kInhibitor][i]};
  }
  EXPECT_NEAR(cue[0], 1 - 0.225, 1e-12);
  const double T = 20, h = 1e-4;
  auto add = [](std::array<double, 4> a, const std::array<double, 4>& b, double f) {
    for (int i = 0; i < 4; ++i) a[i] += f * b[i];
    return a;
  };
  for (int p = 0; p < 2; ++p)
    for (int n = 0; n < static_cast<int>(T / h); ++n) {
      const auto& k = scene.reactions;
      const auto r1 = rates(y[p], wm[p], k, cue[p]),
                 r2 = rates(add(y[p], r1, h / 2), wm[p], k, cue[p]),
                 r3 = rates(add(y[p], r2, h / 2), wm[p], k, cue[p]),
                 r4 = rates(add(y[p], r3, h), wm[p], k, cue[p]);
      for (int i = 0; i < 4; ++i) y[p][i] += h / 6 * (r1[i] + 2 * r2[i] + 2 * r3[i] + r4[i]);
    }
  for (int n = 0; n < static_cast<int>(T / 1e-3); ++n) sim.step(1e-3);
  for (int p = 0; p < 2; ++p)
    for (int k = 0; k < kSpecies; ++k)
      EXPECT_NEAR(s.C[k][probes[p]], y[p][k], 2e-3 * std::max(1.0, std::abs(y[p][k])))
          << kSpeciesNames[k] << " at probe " << p;
  // The sides differ by 8x the agreement asked above, so a cue ignored by the engine fails it.
  EXPECT_GT(y[1][0] - y[0][0], 0.015 * y[1][0]) << "more activator up the cue";
}

double activator_moment(const State& s, double angle) {
  double m = 0, total = 0;
  const double c = 0.5 * s.grid.L;
  for (int iy = 0; iy < s.grid.N; ++iy)
    for (int ix = 0; ix < s.grid.N; ++ix) {
      const double a = s.C[kActivator].at(ix, iy);
      m += a * ((s.grid.x(ix) - c) * std::cos(angle) + (s.grid.y(iy) - c) * std::sin(angle));
      total += a;
    }
  return m / total;
}

void run_for(Simulation& sim, double T) {
  double t = 0;
  while (t < T) {
    const double dt = sim.next_dt(T);
    sim.step(dt);
    t += dt;
  }
}

TEST(Chemotaxis, ConservesBothTotalsAndBiasesActivationUpTheCue) {
  for (const double angle : {0.0, std::numbers::pi / 2}) {
    SCOPED_TRACE(angle);
    Simulation sim(scene_from(cued(0.05, angle)));
    auto totals = [&] { return testing::conserved_totals(sim.state()); };
    const auto before = totals();
    run_for(sim, 20);
    const auto after = totals();
    EXPECT_NEAR(after[0] / before[0], 1.0, 1e-12);
    EXPECT_NEAR(after[1] / before[1], 1.0, 1e-12);
    // Activator gathers up the cue and not across it.
    EXPECT_GT(activator_moment(sim.state(), angle), 0.05);
    EXPECT_LT(std::abs(activator_moment(sim.state(), angle + std::numbers::pi / 2)), 1e-9);
  }
}

TEST(Chemotaxis, AZeroCueIsTheSceneWithoutIt) {
  auto without = cued(0.0, 0.0);
  without["effects"].erase("chemotaxis");
  Simulation a(scene_from(cued(0.0, 1.0))), b(scene_from(without));
  run_for(a, 5);
  run_for(b, 5);
  for (int k = 0; k < kSpecies; ++k)
    for (std::size_t i = 0; i < a.state().C[k].size(); ++i)
      ASSERT_EQ(a.state().C[k][i], b.state().C[k][i]) << kSpeciesNames[k] << " " << i;
}

TEST(Chemotaxis, ScenesItCannotRunAreRefusedByName) {
  auto lone = cued(0.05, 0.0);
  lone["effects"].erase("comoving");
  try {
    Simulation sim(scene_from(lone));
    FAIL() << "chemotaxis without comoving";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.effects.chemotaxis: needs a cell kept at the box "
                                         "centre"),
              std::string::npos)
        << e.what();
  }
  // L = 16 um: the corners are 11.3 um away, so |g| must stay below 0.088 / um.
  try {
    Simulation sim(scene_from(cued(-0.09, 0.0)));
    FAIL() << "a cue that turns k1 negative";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.effects.chemotaxis.g"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace amoeba
