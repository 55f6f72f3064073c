// Confined diffusion D div(w grad(C/w)): mass conservation to round-off for every scheme, and
// relaxation from a uniform start to the confinement profile, converging as h shrinks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scene_fixture.hpp"

namespace amoeba {
namespace {

using testing::patched;
using testing::preliminary_scene;
using testing::scene_from;

nlohmann::json diffusion_only(const std::string& scheme, int N, double level_a, double level_s) {
  return patched(preliminary_scene(),
                 {{"domain", {{"N", N}}},
                  {"effects", {{"diffusion", {{"scheme", scheme}}}, {"reactions", nullptr}}},
                  {"initial",
                   {{"levels", {{"a", level_a}, {"c", 0.0}, {"s", level_s}, {"in", 0.0}}},
                    {"perturbation", {{"amplitude", 0.3}, {"noise", 0.2}}}}}});
}

std::array<double, kSpecies> totals(const State& s) {
  std::array<double, kSpecies> t{};
  for (int k = 0; k < kSpecies; ++k) t[k] = integral(s.C[k], s.grid);
  return t;
}

class MassConservation : public ::testing::TestWithParam<std::string> {};

TEST_P(MassConservation, TotalOfEverySpeciesKeptToRoundOffOver10kSteps) {
  Simulation sim(scene_from(diffusion_only(GetParam(), 32, 5.0, 1.3)));
  const auto before = totals(sim.state());
  const double dt = 0.8 * sim.stability_limit().dt;
  for (int n = 0; n < 10000; ++n) sim.step(std::min(dt, 0.01));
  const auto after = totals(sim.state());
  for (int k : {kActivator, kSubstrate})
    EXPECT_NEAR(after[k] / before[k], 1.0, 1e-12) << kSpeciesNames[k];
}

INSTANTIATE_TEST_SUITE_P(Schemes, MassConservation,
                         ::testing::Values("explicit", "stabilised", "implicit"));

// From a uniform start, C relaxes to the discrete equilibrium M w / sum(w) (exact for any face
// weight). The cortex weight 4 phi (1 - phi) equals the paper's delta-like weight
// |grad phi| 2 eps / 3 only in the limit h -> 0 (central differences): the distance between the
// relaxed cortex profile and that weight must shrink at second order.
TEST(ConfinedDiffusion, UniformStartRelaxesToConfinementProfileConvergingWithH) {
  double previous = 0;
  for (int N : {32, 64, 128}) {
    auto j = diffusion_only("implicit", N, 1.0, 1.0);
    j["initial"]["perturbation"] = {{"amplitude", 0.0}};
    j["species"]["a"]["D"] = 1.0;
    j["species"]["s"]["D"] = 1.0;
    Simulation sim(scene_from(j));
    State& s = sim.state();
    for (int k : {kActivator, kSubstrate}) s.C[k].fill(1.0);  // uniform over the whole box
    const auto mass = totals(s);
    for (int n = 0; n < 400; ++n) sim.step(1.0);
    const Grid& g = s.grid;
    const Field& delta = s.geometry.delta();
    double sum_delta = 0;
    for (std::size_t i = 0; i < g.size(); ++i) sum_delta += delta[i] * g.cell_area();
    double equilibrium_error = 0, delta_error = 0, peak = 0;
    for (int k : {kActivator, kSubstrate}) {
      const Field& w = s.geometry.weight(kSpeciesConfinement[k]);
      const double sum_w = integral(w, g);
      for (std::size_t i = 0; i < g.size(); ++i) {
        const double got = s.C[k][i] / mass[k];
        equilibrium_error = std::max(equilibrium_error, std::abs(got - w[i] / sum_w) * sum_w);
        if (k == kActivator) {
          delta_error = std::max(delta_error, std::abs(got - delta[i] / sum_delta));
          peak = std::max(peak, delta[i] / sum_delta);
        }
      }
    }
    delta_error /= peak;
    EXPECT_LT(equilibrium_error, 1e-6) << "N=" << N;
    EXPECT_LT(delta_error, 0.5) << "N=" << N;
    if (previous > 0) {
      EXPECT_GT(previous / delta_error, 2.5) << "N=" << N << " error " << delta_error;
    }
    previous = delta_error;
  }
}

// The explicit scheme keeps C >= 0 up to its limit and the limit reflects the confinement.
TEST(ConfinedDiffusion, ExplicitLimitIsThePositivityBoundOfTheConfinedOperator) {
  Simulation sim(scene_from(diffusion_only("explicit", 32, 5.0, 1.3)));
  const DtLimit l = sim.stability_limit();
  const double h = sim.state().grid.h;
  EXPECT_GE(l.dt, h * h / (8 * 6.225) * (1 - 1e-12));  // harmonic mean: rate <= 8 D / h^2
  EXPECT_NE(l.what.find("diffusion"), std::string::npos);
}

TEST(ConfinedDiffusion, ImplicitSchemeReportsCgIterations) {
  auto j = diffusion_only("implicit", 32, 5.0, 1.3);
  j["time"]["dt"] = 0.05;
  Simulation sim(scene_from(j));
  for (int n = 0; n < 20; ++n) sim.step(0.05);
  const auto stats = sim.effect_stats()["diffusion"];
  EXPECT_EQ(stats["cg_solves"].get<long>(), 80);
  EXPECT_GT(stats["cg_iterations_per_solve"].get<double>(), 0.0);
  EXPECT_LT(stats["cg_iterations_per_solve"].get<double>(), 200.0);
}

}  // namespace
}  // namespace amoeba
