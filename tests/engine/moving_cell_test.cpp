// The moving cell through the Simulation: a resting circle stays at rest, a perturbed circle
// relaxes, a fixed activator patch drives protrusion and Marangoni flow the right way, the
// co-moving box shifts exactly, species are conserved while the cell moves.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "motile_fixture.hpp"

namespace amoeba {
namespace {

using test::kMechanicsOnly;
using test::motile_scene;
using test::run_until;

TEST(MovingCell, StaticCircleStaysACircleWithBoundedSpuriousCurrents) {
  Simulation sim(motile_scene(kMechanicsOnly));
  const State& s = sim.state();
  const double A0 = s.geometry.area(), h = s.grid.h;
  double v_max = 0;
  while (s.t < 100 - 1e-12) {
    sim.step(sim.next_dt(100));
    v_max = std::max({v_max, s.vx.max_abs(), s.vy.max_abs()});
  }
  const auto contour = test::half_contour(s.grid, s.phi);
  const auto r = test::radius_stats(contour, test::centre_of_mass(s.grid, s.phi));
  EXPECT_LT(r.max_deviation, h / 4);
  EXPECT_NEAR(r.mean, 5.0, h / 4);
  EXPECT_LT(std::abs(s.geometry.area() - A0) / A0, 0.005);
  // Spurious currents: below 1e-3 of the capillary velocity scale sigma0 / (rho nu) = 1 um/s.
  EXPECT_LT(v_max, 1e-3);
  RecordProperty("spurious_v_max", std::to_string(v_max));
  RecordProperty("contour_deviation_over_h", std::to_string(r.max_deviation / h));
}

TEST(MovingCell, PerturbedCircleRelaxesMonotonically) {
  nlohmann::json patch = kMechanicsOnly;
  patch["cell"] = {{"modes", {{{"m", 3}, {"amplitude", 0.08}, {"phase", 0.0}}}}};
  Simulation sim(motile_scene(patch));
  const State& s = sim.state();
  // The bump height: largest deviation of the contour radius from its mean.
  auto amplitude = [&] {
    return test::radius_stats(test::half_contour(s.grid, s.phi),
                              test::centre_of_mass(s.grid, s.phi))
        .max_deviation;
  };
  const double a0 = amplitude();
  EXPECT_NEAR(a0, 0.08 * 5.0, 0.05);
  double previous = a0;
  for (int k = 1; k <= 10; ++k) {
    run_until(sim, 2.0 * k);
    const double a = amplitude();
    EXPECT_LT(a, previous) << "t = " << s.t;
    previous = a;
  }
  EXPECT_LT(previous, 0.5 * a0);
}

// Cortex activator concentrated on the +x side (a fixed patch: no reaction-diffusion).
nlohmann::json patch_scene(double kC, double k_sigma) {
  nlohmann::json patch = kMechanicsOnly;
  patch["mechanics"] = {{"kC", kC}, {"k_sigma", k_sigma}};
  patch["initial"] = {{"perturbation", {{"mode", 1}, {"amplitude", 0.9}, {"noise", 0.0}}}};
  patch["effects"]["protrusion"] = nlohmann::json::object();
  patch["effects"]["marangoni"] = nlohmann::json::object();
  return patch;
}

TEST(MovingCell, ProtrusionMovesTheCellTowardThePatch) {
  Simulation sim(motile_scene(patch_scene(0.04, 0.0)));
  const State& s = sim.state();
  const auto c0 = test::centre_of_mass(s.grid, s.phi);
  run_until(sim, 10.0);
  const auto c1 = test::centre_of_mass(s.grid, s.phi);
  EXPECT_GT(c1.x - c0.x, 0.05);  // um in 10 s
  EXPECT_LT(std::abs(c1.y - c0.y), 0.1 * (c1.x - c0.x));
}

// Mean velocity along the cortex toward the patch, on the flanks (|theta| in 40..80 degrees):
// positive when the cortical flow runs toward the patch.
double flank_flow_toward_patch(const State& s) {
  const Grid& g = s.grid;
  const auto c = test::centre_of_mass(g, s.phi);
  double sum = 0, weight = 0;
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double dx = g.x(ix) - c.x, dy = g.y(iy) - c.y, theta = std::atan2(dy, dx);
      const double deg = std::abs(theta) * 180 / std::numbers::pi;
      if (deg < 40 || deg > 80) continue;
      // Tangent pointing toward theta = 0 (the patch): clockwise above the axis.
      const double tx = dy > 0 ? std::sin(theta) : -std::sin(theta);
      const double ty = dy > 0 ? -std::cos(theta) : std::cos(theta);
      const double w = s.geometry.delta().at(ix, iy);
      sum += w * (tx * s.vx.at(ix, iy) + ty * s.vy.at(ix, iy));
      weight += w;
    }
  return sum / weight;
}

TEST(MovingCell, MarangoniFlowRunsTowardHighTension) {
  for (double k_sigma : {0.03, -0.03}) {
    Simulation sim(motile_scene(patch_scene(0.0, k_sigma)));
    sim.step(sim.next_dt(1.0));
    const double toward = flank_flow_toward_patch(sim.state());
    // k_sigma > 0: tension peaks on the patch, the flow runs toward it; k_sigma < 0: away.
    if (k_sigma > 0) {
      EXPECT_GT(toward, 0) << "k_sigma = " << k_sigma;
    } else {
      EXPECT_LT(toward, 0) << "k_sigma = " << k_sigma;
    }
  }
}

TEST(MovingCell, ComovingBoxShiftsByWholeCellsAndKeepsTheTrajectory) {
  const double h = 16.0 / 64;
  // A 24 um box: phi's tails at the box edge are below round-off, so the COM is exact.
  nlohmann::json patch = kMechanicsOnly;
  patch["domain"] = {{"L", 24.0}, {"N", 96}};
  patch["cell"] = {{"center", {12.0 + 3 * h + 0.1 * h, 12.0 - 2 * h}}};
  for (const char* name : {"levelset", "reinit", "flow", "tension", "area", "drag"})
    patch["effects"][name] = nullptr;  // a frozen cell: only the box moves
  patch["effects"]["comoving"] = nlohmann::json::object();
  Simulation sim(motile_scene(patch));
  const State& s = sim.state();
  const Field before = s.phi;
  const auto c0 = test::centre_of_mass(s.grid, s.phi);
  sim.step(0.01);
  const auto c1 = test::centre_of_mass(s.grid, s.phi);
  EXPECT_DOUBLE_EQ(s.origin[0], 3 * h);
  EXPECT_DOUBLE_EQ(s.origin[1], -2 * h);
  EXPECT_NEAR(s.origin[0] + c1.x, c0.x, 1e-12);
  EXPECT_NEAR(s.origin[1] + c1.y, c0.y, 1e-12);
  const int N = s.grid.N;
  for (int iy = 0; iy < N; ++iy)
    for (int ix = 0; ix < N; ++ix)
      ASSERT_EQ(s.phi.at(ix, iy), before.at((ix + 3) % N, (iy - 2 + N) % N));
}

TEST(MovingCell, SpeciesAreConservedWhileTheCellMoves) {
  // 10^4 steps of the full coupled motion with diffusion and advection (no reactions, so each
  // species on its own is conserved), on a coarse 32^2 box.
  nlohmann::json patch = patch_scene(0.04, -0.03);
  patch["domain"] = {{"L", 16.0}, {"N", 32}};
  patch["effects"]["diffusion"] = {{"scheme", "explicit"}};
  patch["effects"]["advection"] = nlohmann::json::object();
  patch["effects"]["comoving"] = nlohmann::json::object();
  patch["time"] = {{"dt", 0.005}};
  Simulation sim(motile_scene(patch));
  const State& s = sim.state();
  std::array<double, kSpecies> total{};
  for (int k = 0; k < kSpecies; ++k) total[k] = s.C[k].sum();
  const auto c0 = test::centre_of_mass(s.grid, s.phi);
  for (int n = 0; n < 10000; ++n) sim.step(0.005);
  for (int k = 0; k < kSpecies; ++k)
    EXPECT_LT(std::abs(s.C[k].sum() - total[k]) / total[k], 1e-10) << kSpeciesNames[k];
  const auto c1 = test::centre_of_mass(s.grid, s.phi);
  EXPECT_GT(std::hypot(s.origin[0] + c1.x - c0.x, s.origin[1] + c1.y - c0.y), 0.1);  // it moved
}

}  // namespace
}  // namespace amoeba
