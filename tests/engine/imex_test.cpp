// The IMEX integrator (scene/integrator.hpp): both conserved pools to round-off over 10^4 steps
// on a frozen and on a moving cell; first order on the well-mixed reaction system against an
// independent RK4 reference; an exact steady state of a stiff reaction-diffusion balance at a
// step far beyond the reaction time; the error controller's local error within its tolerance,
// and dt shrinking as a patch forms; positivity without clipping.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/confined_diffusion.hpp"
#include "core/geometry.hpp"
#include "core/implicit_diffusion.hpp"
#include "motile_fixture.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

using testing::patched;
using testing::preliminary_scene;
using testing::scene_from;

const nlohmann::json kImex = {{"time", {{"integrator", "imex"}}},
                              {"effects", {{"diffusion", {{"scheme", "implicit_cytosol"}}}}}};

std::array<double, 2> pools(const State& s) {
  return {integral(s.C[kSubstrate], s.grid) + integral(s.C[kActivator], s.grid) +
              integral(s.C[kComplex], s.grid),
          integral(s.C[kInhibitor], s.grid) + integral(s.C[kComplex], s.grid)};
}

double smallest_concentration(const State& s) {
  double lo = 0;
  for (const Field& c : s.C) lo = std::min(lo, c.min());
  return lo;
}

TEST(Imex, ConservesBothPoolsToRoundOffOverTenThousandStepsFrozen) {
  auto j = patched(preliminary_scene(), kImex);
  j.merge_patch({{"domain", {{"N", 32}}}, {"initial", {{"perturbation", {{"noise", 0.1}}}}}});
  Simulation sim(scene_from(j));
  const auto before = pools(sim.state());
  for (int n = 0; n < 10000; ++n) sim.step(sim.next_dt(1e9));
  const auto after = pools(sim.state());
  EXPECT_GT(sim.state().t, 100.0) << "dt should follow accuracy, not the reaction rate";
  EXPECT_NEAR(after[0] / before[0], 1.0, 1e-12);
  EXPECT_NEAR(after[1] / before[1], 1.0, 1e-12);
  EXPECT_GE(smallest_concentration(sim.state()), 0.0);
}

TEST(Imex, ConservesBothPoolsToRoundOffOverTenThousandStepsMoving) {
  nlohmann::json patch = kImex;
  patch["domain"] = {{"L", 16.0}, {"N", 32}};
  patch["mechanics"] = {{"kC", 0.06}, {"k_sigma", -0.03}, {"sigma0", 3.0}};
  Simulation sim(test::motile_scene(patch));
  const auto before = pools(sim.state());
  for (int n = 0; n < 10000; ++n) sim.step(sim.next_dt(1e9));
  const State& s = sim.state();
  const auto after = pools(s);
  EXPECT_GT(std::abs(s.origin[0]) + std::abs(s.origin[1]) + s.vx.max_abs(), 0.0);
  EXPECT_NEAR(after[0] / before[0], 1.0, 1e-12);
  EXPECT_NEAR(after[1] / before[1], 1.0, 1e-12);
  EXPECT_GE(smallest_concentration(s), -1e-10 * s.C[kActivator].max());
}

// The rates, written out independently of the engine.
std::array<double, 4> rates(const std::array<double, 4>& y, double wm, const Reactions& k) {
  const double a = y[0], c = y[1], s = y[2], in = y[3];
  const double G = s * (1 - a / k.a_max) * (k.k1 * wm + k.k11 * a + k.k12 * c);
  const double F = k.k2 * a * in, B = k.k3 * c;
  return {G - F, F - B, B - G, B - F};
}

std::array<double, 4> rk4(std::array<double, 4> y, double wm, const Reactions& k, double T) {
  const int n = std::max(1, static_cast<int>(std::ceil(T / 1e-4)));
  const double h = T / n;
  auto add = [](std::array<double, 4> a, const std::array<double, 4>& b, double f) {
    for (int i = 0; i < 4; ++i) a[i] += f * b[i];
    return a;
  };
  for (int m = 0; m < n; ++m) {
    const auto k1 = rates(y, wm, k), k2 = rates(add(y, k1, h / 2), wm, k),
               k3 = rates(add(y, k2, h / 2), wm, k), k4 = rates(add(y, k3, h), wm, k);
    for (int i = 0; i < 4; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return y;
}

// Reactions only (cells independent), with a patch-sized activator so that k2 a is stiff.
nlohmann::json well_mixed(const nlohmann::json& time) {
  auto j = patched(preliminary_scene(),
                   {{"domain", {{"N", 16}, {"L", 8.0}}},
                    {"cell", {{"R0", 2.5}}},
                    {"effects", {{"diffusion", nullptr}}},
                    {"initial", {{"levels", {{"a", 40.0}, {"c", 5.0}, {"s", 2.0}, {"in", 0.6}}}}}});
  j["time"] = time;
  j["time"]["integrator"] = "imex";
  j["time"]["end"] = 100.0;
  return j;
}

constexpr int kProbeX = 8, kProbeY = 3;  // a cell in the cortex

std::array<double, 4> probe(const State& s) {
  const std::size_t i = s.grid.index(kProbeX, kProbeY);
  return {s.C[kActivator][i], s.C[kComplex][i], s.C[kSubstrate][i], s.C[kInhibitor][i]};
}

double relative_error(const std::array<double, 4>& y, const std::array<double, 4>& ref) {
  double e = 0;
  for (int k = 0; k < 4; ++k) e = std::max(e, std::abs(y[k] - ref[k]) / (1.0 + std::abs(ref[k])));
  return e;
}

TEST(Imex, FirstOrderOnTheWellMixedReactionSystem) {
  const double T = 0.4;  // within the transient (the state is at its fixed point by ~3 s)
  std::vector<double> errors;
  for (double dt : {0.02, 0.01, 0.005, 0.0025}) {
    const Scene scene = scene_from(well_mixed({{"dt", dt}}));
    Simulation sim(scene);
    const std::size_t i = sim.state().grid.index(kProbeX, kProbeY);
    const double wm = sim.state().geometry.weight_cortex()[i];
    ASSERT_GT(wm, 0.05);
    ASSERT_GT(scene.reactions.k2 * probe(sim.state())[0] * dt, 10.0 * dt) << "not stiff";
    const auto ref = rk4(probe(sim.state()), wm, scene.reactions, T);
    while (sim.state().t < T - 1e-12) sim.step(sim.next_dt(T));
    errors.push_back(relative_error(probe(sim.state()), ref));
  }
  for (std::size_t n = 1; n < errors.size(); ++n) {
    const double order = std::log2(errors[n - 1] / errors[n]);
    EXPECT_GT(order, 0.85) << "dt halving " << n << ": errors " << errors[n - 1] << " -> "
                           << errors[n];
    EXPECT_LT(order, 1.3) << "dt halving " << n;
  }
  EXPECT_LT(errors.back(), 1e-2);
  RecordProperty("error_at_dt_0.0025", std::to_string(errors.back()));
}

// A sink balanced by diffusion, as the inhibitor in a patch: consumed at up to 500 /s on one
// side of the cortex, supplied uniformly through the cytosol. The implicit solve of sink and
// diffusion together has the balance S - r C + D L C = 0 as its fixed point at any dt, here
// up to 40 reaction times per step (a split step would miss it by ~exp(-r dt / 2)).
TEST(Imex, StiffReactionDiffusionBalanceIsExactAtLargeSteps) {
  const Grid g(32, 16.0);
  Field phi(g);
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double r = std::hypot(g.x(ix) - 8.0, g.y(iy) - 8.0);
      phi.at(ix, iy) = 0.5 * (1 - std::tanh((r - 5.0) / (1.0 / 3)));
    }
  Geometry geometry(g, phi);
  ConfinedOperator op(g);
  op.rebuild(geometry.weight_bulk());
  const Field& wm = geometry.weight_cortex();
  LinearSink sink{Field(g), Field(g), Field(g)};
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double x = g.x(static_cast<int>(i % g.N));
    sink.rate[i] = x > 8.0 ? 500.0 * wm[i] : 0.0;  // a patch on the right half of the cortex
    sink.source[i] = 0.2 * geometry.weight_bulk()[i];
  }
  ImplicitConfinedDiffusion solver(g, 1e-12, 20000);
  // Backward-Euler steps of 10^4 s converge on the steady balance (each cuts the distance to it
  // by 1 / (1 + dt lambda_min) ~ 1e-2: the slowest mode is diffusion across the cell).
  Field steady(g);
  for (int n = 0; n < 6; ++n) {
    const CgResult r = solver.step(op, 2.879, 1e4, steady, &sink);
    ASSERT_TRUE(r.converged) << r.iterations << " iterations, residual " << r.relative_residual;
  }
  for (double dt : {0.005, 0.08}) {
    Field C = steady;
    for (int n = 0; n < 50; ++n) ASSERT_TRUE(solver.step(op, 2.879, dt, C, &sink).converged);
    double worst = 0;
    for (std::size_t i = 0; i < C.size(); ++i)
      worst = std::max(worst, std::abs(C[i] - steady[i]) / steady.max());
    EXPECT_LT(worst, 1e-8) << "dt " << dt << " (r dt up to " << 500 * dt << ")";
  }
  // The balance is a real one: the patch side holds far less inhibitor than the other.
  EXPECT_LT(steady.at(26, 16), 0.5 * steady.at(5, 16));
}

TEST(Imex, ErrorControllerKeepsTheLocalErrorWithinTolerance) {
  for (double tol : {1e-2, 1e-3, 1e-4}) {
    const Scene scene = scene_from(well_mixed({{"tolerance", tol}}));
    Simulation sim(scene);
    const std::size_t i = sim.state().grid.index(kProbeX, kProbeY);
    const double wm = sim.state().geometry.weight_cortex()[i];
    double worst = 0;
    int steps = 0;
    while (sim.state().t < 20.0) {
      const auto y0 = probe(sim.state());
      const double dt = sim.next_dt(20.0);
      sim.step(dt);
      // The local error of this step against the reference from the same start, in units
      // of the tolerance (the scale of the estimate: |y| + pool mean, here >= 1).
      const auto ref = rk4(y0, wm, scene.reactions, dt);
      worst = std::max(worst, relative_error(probe(sim.state()), ref) / tol);
      ++steps;
    }
    EXPECT_LT(worst, 2.0) << "tolerance " << tol;
    RecordProperty("steps_at_tolerance_" + std::to_string(tol), steps);
  }
}

TEST(Imex, StepShrinksAsAPatchForms) {
  // From near-uniform levels the activator self-amplifies into a patch over ~50 s (the rotation
  // profile's parameters), then settles; the controller must take small steps while it grows.
  auto j = patched(nlohmann::json::parse(std::ifstream(std::string(AMOEBA_SOURCE_DIR) +
                                                       "/engine/scenes/profile_rotation.json")),
                   kImex);
  j.merge_patch({{"domain", {{"N", 32}}}, {"initial", {{"perturbation", {{"noise", 0.05}}}}}});
  Simulation sim(scene_from(j));
  const double a_start = sim.state().C[kActivator].max();
  double dt_growing = 1e9, dt_settled = 1e9, a_grown = 0;
  while (sim.state().t < 150.0) {
    const double dt = sim.next_dt(150.0);
    sim.step(dt);
    const double t = sim.state().t;
    if (t > 15.0 && t < 45.0) dt_growing = std::min(dt_growing, dt);
    if (t > 45.0 && t < 50.0) a_grown = std::max(a_grown, sim.state().C[kActivator].max());
    if (t > 100.0 && t < 149.0) dt_settled = std::min(dt_settled, dt);
  }
  ASSERT_GT(a_grown, 3.0 * a_start) << "no patch formed";
  EXPECT_LT(dt_growing, 0.5 * dt_settled);
}

TEST(Imex, StepBelowTheFloorStopsTheRunByName) {
  // A tolerance far below what the floor allows: the controller's dt falls under dt_min and
  // the run stops, naming both, instead of crawling on.
  nlohmann::json time = {{"tolerance", 1e-8}, {"dt_min", 5e-4}};
  Simulation sim(scene_from(well_mixed(time)));
  try {
    for (int n = 0; n < 1000; ++n) sim.step(sim.next_dt(100.0));
    FAIL() << "expected a named stop";
  } catch (const Instability& e) {
    EXPECT_EQ(e.effect, "time");
    EXPECT_NE(std::string(e.what()).find("fell below dt_min"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("error estimate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace amoeba
