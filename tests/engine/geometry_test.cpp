// Normal, curvature and caching of the geometry derived from phi.
#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry.hpp"

namespace amoeba {
namespace {

// The model's tanh profile of a circle of radius R centred in the box.
Field circle(const Grid& g, double R, double eps) {
  Field phi(g);
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double r = std::hypot(g.x(ix) - 0.5 * g.L, g.y(iy) - 0.5 * g.L);
      phi.at(ix, iy) = 0.5 * (1 - std::tanh((r - R) / (eps / 3)));
    }
  return phi;
}

TEST(Geometry, NormalPointsOutwardAndIsUnitOnTheInterface) {
  const Grid g(64, 16.0);
  const Field phi = circle(g, 5.0, 4 * g.h);
  const Geometry geo(g, phi);
  const Field &nx = geo.normal_x(), &ny = geo.normal_y();
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double dx = g.x(ix) - 8, dy = g.y(iy) - 8, r = std::hypot(dx, dy);
      if (std::abs(r - 5) > 2 * g.h) continue;
      EXPECT_NEAR(nx.at(ix, iy) * nx.at(ix, iy) + ny.at(ix, iy) * ny.at(ix, iy), 1.0, 1e-12);
      EXPECT_GT((nx.at(ix, iy) * dx + ny.at(ix, iy) * dy) / r, 0.99);
    }
}

TEST(Geometry, CurvatureOfACircleIsOneOverRadiusAtSecondOrder) {
  double previous = 0;
  for (int N : {64, 128, 256}) {
    const Grid g(N, 16.0);
    const double eps = 1.0;  // fixed physical width: the profile is resolved ever better
    const Field phi = circle(g, 5.0, eps);
    const Geometry geo(g, phi);
    const Field& kappa = geo.kappa();
    double err = 0;
    for (int iy = 0; iy < N; ++iy)
      for (int ix = 0; ix < N; ++ix) {
        const double r = std::hypot(g.x(ix) - 8, g.y(iy) - 8);
        if (std::abs(r - 5) < 0.5 * eps) err = std::max(err, std::abs(kappa.at(ix, iy) - 1 / r));
      }
    EXPECT_LT(err, 0.2 * 0.2) << "N=" << N;  // within 20 % of 1/R even at eps = 4h
    if (previous > 0) {
      EXPECT_GT(previous / err, 2.8) << "N=" << N;
    }
    previous = err;
  }
}

TEST(Geometry, NormalFadesToZeroWherePhiIsFlat) {
  const Grid g(32, 16.0);
  const Field phi(g, 1.0);
  const Geometry geo(g, phi);
  EXPECT_EQ(geo.normal_x().max_abs(), 0.0);
  EXPECT_EQ(geo.kappa().max_abs(), 0.0);
}

TEST(Geometry, QuantitiesRecomputeOnlyAfterPhiChanged) {
  const Grid g(32, 16.0);
  Field phi = circle(g, 5.0, 1.0);
  Geometry geo(g, phi);
  geo.kappa();
  geo.normal_x();
  geo.delta();
  const long once = geo.recomputations();
  geo.kappa();
  geo.normal_y();
  geo.delta();
  geo.grad_x();
  EXPECT_EQ(geo.recomputations(), once);
  phi[0] += 1e-3;
  geo.phi_changed();
  geo.kappa();
  EXPECT_GT(geo.recomputations(), once);
}

}  // namespace
}  // namespace amoeba
