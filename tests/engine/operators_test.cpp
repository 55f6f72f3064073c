// Second-order convergence of the periodic operators on smooth functions.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "core/operators.hpp"

namespace amoeba {
namespace {

constexpr double kL = 2.0;
constexpr double kTwoPi = 2 * std::numbers::pi;

double f(double x, double y) {
  return std::sin(kTwoPi * x / kL) * std::cos(2 * kTwoPi * y / kL) +
         0.3 * std::cos(kTwoPi * (x + y) / kL);
}
double fx(double x, double y) {
  return kTwoPi / kL * std::cos(kTwoPi * x / kL) * std::cos(2 * kTwoPi * y / kL) -
         0.3 * kTwoPi / kL * std::sin(kTwoPi * (x + y) / kL);
}
double lap(double x, double y) {
  const double k = kTwoPi / kL;
  return -5 * k * k * std::sin(k * x) * std::cos(2 * k * y) -
         0.3 * 2 * k * k * std::cos(k * (x + y));
}

Field sample(const Grid& g, const std::function<double(double, double)>& fn) {
  Field out(g);
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) out.at(ix, iy) = fn(g.x(ix), g.y(iy));
  return out;
}

double max_error(const Field& a, const Field& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

// Error ratio about 4 per halving of h, for an operator applied to the sampled f and compared
// with the sampled exact result.
void expect_second_order(const std::function<void(const Grid&, const Field&, Field&)>& op,
                         const std::function<double(double, double)>& exact) {
  double prev = 0;
  for (int N : {32, 64, 128, 256}) {
    Grid g(N, kL);
    Field out(g);
    op(g, sample(g, f), out);
    const double err = max_error(out, sample(g, exact));
    if (prev > 0) {
      EXPECT_NEAR(prev / err, 4.0, 0.3) << "N=" << N;
    }
    prev = err;
  }
}

TEST(Operators, GradientConvergesAtSecondOrder) {
  expect_second_order(
      [](const Grid& g, const Field& u, Field& out) {
        Field gy(g);
        gradient(g, u, out, gy);
      },
      fx);
}

TEST(Operators, LaplacianConvergesAtSecondOrder) {
  expect_second_order([](const Grid& g, const Field& u, Field& out) { laplacian(g, u, out); }, lap);
}

TEST(Operators, DivergenceOfGradientConvergesToLaplacian) {
  expect_second_order(
      [](const Grid& g, const Field& u, Field& out) {
        Field gx(g), gy(g);
        gradient(g, u, gx, gy);
        divergence(g, gx, gy, out);
      },
      lap);
}

TEST(Operators, FaceFluxFormEqualsLaplacianAndConservesExactly) {
  Grid g(32, kL);
  Field u = sample(g, f), e(g), n(g), conv(g), l(g);
  face_gradient(g, u, e, n);
  add_flux_convergence(g, e, n, -1.0, conv);  // -(-div grad u) = lap u
  laplacian(g, u, l);
  EXPECT_LT(max_error(conv, l), 1e-10);
  Field any(g, 0.0);
  add_flux_convergence(g, u, sample(g, fx), 1.0, any);  // arbitrary face fluxes
  EXPECT_LT(std::abs(any.sum()), 1e-11 * any.max_abs() * g.size());
}

}  // namespace
}  // namespace amoeba
