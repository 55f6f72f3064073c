// Conservative reinitialisation: conserves integral phi, keeps the phi = 1/2 contour, restores
// a degraded profile.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/geometry.hpp"
#include "core/reinit.hpp"

namespace amoeba {
namespace {

// Tanh profile of r0(theta) = R (1 + A cos(m theta)) about the box centre, width eps.
Field shape(const Grid& g, double R, double eps, int m = 0, double A = 0) {
  Field phi(g);
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double dx = g.x(ix) - 0.5 * g.L, dy = g.y(iy) - 0.5 * g.L;
      const double r0 = R * (1 + A * std::cos(m * std::atan2(dy, dx)));
      phi.at(ix, iy) = 0.5 * (1 - std::tanh((std::hypot(dx, dy) - r0) / (eps / 3)));
    }
  return phi;
}

// Radius of the phi = 1/2 contour along each grid row and column through the centre region,
// by linear interpolation across the crossing; returns the largest |r - R|.
double contour_deviation(const Grid& g, const Field& phi, double R) {
  double worst = 0;
  const double c = 0.5 * g.L;
  auto check = [&](double x0, double y0, double x1, double y1, double p0, double p1) {
    if ((p0 - 0.5) * (p1 - 0.5) > 0 || p0 == p1) return;
    const double s = (0.5 - p0) / (p1 - p0);
    const double r = std::hypot(x0 + s * (x1 - x0) - c, y0 + s * (y1 - y0) - c);
    worst = std::max(worst, std::abs(r - R));
  };
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix + 1 < g.N; ++ix) {
      check(g.x(ix), g.y(iy), g.x(ix + 1), g.y(iy), phi.at(ix, iy), phi.at(ix + 1, iy));
      check(g.x(iy), g.y(ix), g.x(iy), g.y(ix + 1), phi.at(iy, ix), phi.at(iy, ix + 1));
    }
  return worst;
}

TEST(Reinit, ThousandApplicationsKeepTheContourAndTheIntegral) {
  const Grid g(64, 16.0);
  const double eps = 4 * g.h, R = 5.0;
  Field phi = shape(g, R, eps);
  const double before = phi.sum(), initial_dev = contour_deviation(g, phi, R);
  Reinitializer reinit(g, eps);
  for (int n = 0; n < 1000; ++n) reinit.apply(phi, 2, 0.8 * reinit.max_dtau());
  EXPECT_LT(std::abs(phi.sum() - before) / before, 1e-10);
  EXPECT_LT(contour_deviation(g, phi, R), initial_dev + g.h / 10);
  EXPECT_LT(contour_deviation(g, phi, R), g.h / 10);
  // The profile is still a tanh of the right width: delta peaks near 3 / (2 eps).
  Geometry geo(g, phi);
  EXPECT_NEAR(geo.delta().max() * 2 * eps / 3, 1.0, 0.1);
}

TEST(Reinit, KeepsAPerturbedShape) {
  const Grid g(64, 16.0);
  const double eps = 4 * g.h;
  Field phi = shape(g, 5.0, eps, 3, 0.1), start = phi;
  const double before = phi.sum();
  Reinitializer reinit(g, eps);
  for (int n = 0; n < 200; ++n) reinit.apply(phi, 2, 0.8 * reinit.max_dtau());
  EXPECT_LT(std::abs(phi.sum() - before) / before, 1e-12);
  double change = 0;
  for (std::size_t i = 0; i < g.size(); ++i) change = std::max(change, std::abs(phi[i] - start[i]));
  EXPECT_LT(change, 0.05);
}

TEST(Reinit, RestoresAWidenedProfile) {
  const Grid g(64, 16.0);
  const double eps = 4 * g.h, R = 5.0;
  Field phi = shape(g, R, 2 * eps);  // twice too wide, as advection leaves it
  const double before = phi.sum();
  Reinitializer reinit(g, eps);
  for (int n = 0; n < 300; ++n) reinit.apply(phi, 2, 0.8 * reinit.max_dtau());
  Geometry geo(g, phi);
  EXPECT_NEAR(geo.delta().max() * 2 * eps / 3, 1.0, 0.1);
  EXPECT_LT(std::abs(phi.sum() - before) / before, 1e-12);
  EXPECT_LT(contour_deviation(g, phi, R), g.h / 4);
}

TEST(Reinit, StableLimitIsSetByTheNormalDiffusion) {
  const Grid g(32, 8.0);
  Reinitializer reinit(g, 4 * g.h);
  EXPECT_DOUBLE_EQ(reinit.eps_ok(), 4 * g.h / 6);
  EXPECT_DOUBLE_EQ(reinit.max_dtau(), g.h * g.h / (8 * reinit.eps_ok()));
}

}  // namespace
}  // namespace amoeba
