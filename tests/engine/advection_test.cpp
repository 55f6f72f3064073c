// Advection: solid-body rotation of a blob for one full turn.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/operators.hpp"
#include "core/transport.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

using testing::scene_from;

struct TurnResult {
  double mass_drift, undershoot, overshoot, l1_error, divergence;
};

TurnResult one_turn(int N) {
  const double omega = 0.1;
  nlohmann::json j = testing::preliminary_scene();
  j["domain"] = {{"L", 16.0}, {"N", N}};
  j["eps"] = 2.0;
  j["cell"] = {{"R0", 2.0}, {"center", {11.0, 8.0}}};  // a disc 3 um off the rotation axis
  j["initial"] = {{"levels", {{"a", 0.0}, {"c", 0.0}, {"s", 1.0}, {"in", 0.0}}}};
  j["effects"] = {{"prescribed_flow", {{"omega", omega}}}, {"advection", nlohmann::json::object()}};
  j["time"]["end"] = 2 * std::numbers::pi / omega;
  Simulation sim(scene_from(j));
  State& s = sim.state();
  const Field start = s.C[kS];
  const double m0 = integral(start, s.grid), lo = start.min(), hi = start.max();
  Field div(s.grid);
  div.fill(0);
  add_flux_convergence(s.grid, s.u_east, s.v_north, -1.0, div);
  while (s.t < j["time"]["end"].get<double>() * (1 - 1e-12))
    sim.step(sim.next_dt(j["time"]["end"].get<double>()));
  double l1 = 0;
  for (std::size_t i = 0; i < start.size(); ++i) l1 += std::abs(s.C[kS][i] - start[i]);
  return {std::abs(integral(s.C[kS], s.grid) / m0 - 1), lo - s.C[kS].min(), s.C[kS].max() - hi,
          l1 * s.grid.cell_area() / m0, div.max_abs()};
}

TEST(Advection, SolidBodyRotationReturnsConservedBoundedAndConverging) {
  double previous = 0;
  for (int N : {32, 64, 128}) {
    const TurnResult r = one_turn(N);
    EXPECT_LT(r.mass_drift, 1e-12) << "N=" << N;
    EXPECT_LT(r.undershoot, 1e-12) << "no new minimum, N=" << N;
    EXPECT_LT(r.overshoot, 1e-12) << "no new maximum, N=" << N;
    EXPECT_LT(r.divergence, 1e-12) << "prescribed flow is discretely divergence-free";
    if (previous > 0) {
      EXPECT_LT(r.l1_error, 0.7 * previous) << "N=" << N;
    }
    previous = r.l1_error;
  }
  EXPECT_LT(previous, 0.1);
}

}  // namespace
}  // namespace amoeba
