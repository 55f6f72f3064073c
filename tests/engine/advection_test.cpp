// Advection: solid-body rotation of a blob for one full turn.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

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
  const Field start = s.C[kSubstrate];
  const double m0 = integral(start, s.grid), lo = start.min(), hi = start.max();
  Field div(s.grid);
  div.fill(0);
  add_flux_convergence(s.grid, s.u_east, s.v_north, -1.0, div);
  while (s.t < j["time"]["end"].get<double>() * (1 - 1e-12))
    sim.step(sim.next_dt(j["time"]["end"].get<double>()));
  double l1 = 0;
  for (std::size_t i = 0; i < start.size(); ++i) l1 += std::abs(s.C[kSubstrate][i] - start[i]);
  return {std::abs(integral(s.C[kSubstrate], s.grid) / m0 - 1), lo - s.C[kSubstrate].min(),
          s.C[kSubstrate].max() - hi, l1 * s.grid.cell_area() / m0, div.max_abs()};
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

// The reference face flux, written as the formula reads (periodic wrap per access).
double reference_face(double qm, double q0, double q1, double q2, double u, double courant) {
  auto vl = [](double l, double r) { return l * r > 0 ? 2.0 * (l * r) / (l + r) : 0.0; };
  const double f = 0.5 * (1.0 - courant);
  return u >= 0 ? q0 + f * vl(q0 - qm, q1 - q0) : q1 - f * vl(q1 - q0, q2 - q1);
}

void reference_rhs(const Grid& g, const Field& q, const Field& u, const Field& v, Field& rhs,
                   double dt) {
  const double dt_h = dt / g.h;
  auto w = [&](int i) { return g.wrap(i); };
  auto east = [&](int ix, int iy) {
    const double ue = u.at(ix, iy);
    return ue * reference_face(q.at(w(ix - 1), iy), q.at(ix, iy), q.at(w(ix + 1), iy),
                               q.at(w(ix + 2), iy), ue, std::abs(ue) * dt_h);
  };
  auto north = [&](int ix, int iy) {
    const double vn = v.at(ix, iy);
    return vn * reference_face(q.at(ix, w(iy - 1)), q.at(ix, iy), q.at(ix, w(iy + 1)),
                               q.at(ix, w(iy + 2)), vn, std::abs(vn) * dt_h);
  };
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix)
      rhs.at(ix, iy) -=
          (1.0 / g.h) * (east(ix, iy) - east(w(ix - 1), iy) + north(ix, iy) - north(ix, w(iy - 1)));
}

TEST(Advection, MultiFieldSweepEqualsTheFaceFormulaBitForBit) {
  const Grid g(24, 12.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Field u(g), v(g);
  for (std::size_t i = 0; i < g.size(); ++i) {
    u[i] = 0.4 * uni(rng);
    v[i] = 0.4 * uni(rng);
  }
  std::vector<Field> q(5, Field(g));
  for (std::size_t k = 0; k < q.size(); ++k)
    for (std::size_t i = 0; i < g.size(); ++i)
      q[k][i] = k == 0 ? (i % 7 < 3 ? 1.0 : 0.0) : 2.0 + uni(rng);  // field 0: plateaus, steps
  Advector advector(g);
  for (double dt : {0.0, 0.3}) {
    std::vector<Field> fused(q.size(), Field(g, 0.5)), single(q.size(), Field(g, 0.5));
    std::vector<const Field*> in;
    std::vector<Field*> out;
    for (std::size_t k = 0; k < q.size(); ++k) {
      in.push_back(&q[k]);
      out.push_back(&fused[k]);
    }
    advector.add_rhs(in, u, v, out, dt);
    for (std::size_t k = 0; k < q.size(); ++k) {
      reference_rhs(g, q[k], u, v, single[k], dt);
      for (std::size_t i = 0; i < g.size(); ++i)
        ASSERT_EQ(fused[k][i], single[k][i]) << "field " << k << " cell " << i << " dt " << dt;
    }
    Field wrapped(g, 0.5);
    add_advection_rhs(g, q[1], u, v, wrapped, dt);
    for (std::size_t i = 0; i < g.size(); ++i) ASSERT_EQ(wrapped[i], single[1][i]);
  }
}

}  // namespace
}  // namespace amoeba
