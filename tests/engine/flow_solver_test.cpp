// The spectral flow solver against analytic periodic solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/flow_solver.hpp"
#include "core/operators.hpp"

namespace amoeba {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct Mode {
  int mx, my;
};

// f = (cos(q.x), sin(q.x + 0.3)) on one Fourier mode: a gradient part and a solenoidal part.
void sinusoidal_force(const Grid& g, Mode m, Field& fx, Field& fy) {
  const double qx = kTwoPi * m.mx / g.L, qy = kTwoPi * m.my / g.L;
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double arg = qx * g.x(ix) + qy * g.y(iy);
      fx.at(ix, iy) = std::cos(arg);
      fy.at(ix, iy) = std::sin(arg + 0.3);
    }
}

// The exact solution of the discrete problem for one mode: P(k) f / (nu k^2 + beta) with the
// discrete symbols (central difference for P, five-point Laplacian for k^2). The force in
// complex form: f = Re(F e^{i q.x}), F = (1, -i e^{0.3 i}).
void discrete_solution(const Grid& g, Mode m, double nu, double beta, double extra, Field& ux,
                       Field& uy) {
  const double qx = kTwoPi * m.mx / g.L, qy = kTwoPi * m.my / g.L, h = g.h;
  const double kx = std::sin(qx * h) / h, ky = std::sin(qy * h) / h;
  const double lap =
      4 / (h * h) * (std::pow(std::sin(qx * h / 2), 2) + std::pow(std::sin(qy * h / 2), 2));
  using C = std::complex<double>;
  const C Fx = 1.0, Fy = C(0, -1) * std::exp(C(0, 0.3));
  const C kF = (kx * Fx + ky * Fy) / (kx * kx + ky * ky);
  const C Vx = (Fx - kx * kF) / (extra + nu * lap + beta),
          Vy = (Fy - ky * kF) / (extra + nu * lap + beta);
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const C e = std::exp(C(0, qx * g.x(ix) + qy * g.y(iy)));
      ux.at(ix, iy) = (Vx * e).real();
      uy.at(ix, iy) = (Vy * e).real();
    }
}

double max_diff(const Field& a, const Field& b) {
  double e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

TEST(FlowSolver, StokesBrinkmanMatchesTheDiscreteSolutionToRoundOff) {
  const Grid g(48, 16.0);
  const double nu = 1.0, beta = 0.05;
  FlowSolver solver(g, FlowSolver::Model::stokes, nu, beta, 1.0);
  Field fx(g), fy(g), vx(g), vy(g), p(g), ex(g), ey(g), div(g);
  for (Mode m : {Mode{1, 0}, Mode{2, 3}, Mode{-5, 1}}) {
    sinusoidal_force(g, m, fx, fy);
    solver.solve(fx, fy, 0.0, vx, vy, p);
    discrete_solution(g, m, nu, beta, 0.0, ex, ey);
    const double scale = ex.max_abs() + ey.max_abs();
    EXPECT_LT(max_diff(vx, ex) / scale, 1e-13);
    EXPECT_LT(max_diff(vy, ey) / scale, 1e-13);
    divergence(g, vx, vy, div);
    EXPECT_LT(div.max_abs() * g.h / scale, 1e-14) << "central divergence of v";
  }
  EXPECT_EQ(solver.solves(), 3);
}

TEST(FlowSolver, ConvergesToTheContinuumSolutionAtSecondOrder) {
  const double nu = 1.0, beta = 0.05;
  const Mode m{2, 1};
  double previous = 0;
  for (int N : {32, 64, 128}) {
    const Grid g(N, 16.0);
    FlowSolver solver(g, FlowSolver::Model::stokes, nu, beta, 1.0);
    Field fx(g), fy(g), vx(g), vy(g), p(g), ex(g), ey(g);
    sinusoidal_force(g, m, fx, fy);
    solver.solve(fx, fy, 0.0, vx, vy, p);
    // Continuum solution: the symbols k and k^2 themselves.
    const double qx = kTwoPi * m.mx / g.L, qy = kTwoPi * m.my / g.L;
    using C = std::complex<double>;
    const C Fx = 1.0, Fy = C(0, -1) * std::exp(C(0, 0.3));
    const double q2 = qx * qx + qy * qy;
    const C kF = (qx * Fx + qy * Fy) / q2;
    const C Vx = (Fx - qx * kF) / (nu * q2 + beta), Vy = (Fy - qy * kF) / (nu * q2 + beta);
    double err = 0;
    for (int iy = 0; iy < N; ++iy)
      for (int ix = 0; ix < N; ++ix) {
        const C e = std::exp(C(0, qx * g.x(ix) + qy * g.y(iy)));
        err = std::max({err, std::abs(vx.at(ix, iy) - (Vx * e).real()),
                        std::abs(vy.at(ix, iy) - (Vy * e).real())});
      }
    if (previous > 0) {
      EXPECT_NEAR(previous / err, 4.0, 0.4) << "N=" << N;
    }
    previous = err;
  }
}

TEST(FlowSolver, PressureBalancesAGradientForceExactly) {
  // f = grad(psi): a pure central-difference gradient leaves v = 0 and p = rho psi.
  const Grid g(48, 16.0);
  const double rho = 2.0;
  FlowSolver solver(g, FlowSolver::Model::stokes, 1.0, 0.05, rho);
  Field psi(g), fx(g), fy(g), vx(g), vy(g), p(g);
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix)
      psi.at(ix, iy) = std::exp(-std::pow(g.x(ix) - 8, 2) - 0.5 * std::pow(g.y(iy) - 7, 2));
  const double mean = psi.sum() / g.size();
  gradient(g, psi, fx, fy);
  solver.solve(fx, fy, 0.0, vx, vy, p);
  EXPECT_LT(vx.max_abs() + vy.max_abs(), 1e-14);
  double err = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    err = std::max(err, std::abs(p[i] - rho * (psi[i] - mean)));
  EXPECT_LT(err, 1e-13);
}

TEST(FlowSolver, TransientDecayRateIsTheBackwardEulerFactorExactly) {
  const Grid g(48, 16.0);
  const double nu = 0.7, beta = 0.05, dt = 0.1;
  FlowSolver solver(g, FlowSolver::Model::transient, nu, beta, 1.0);
  const Mode m{3, -2};
  Field fx(g), fy(g), vx(g), vy(g), p(g), zero(g), ex(g), ey(g);
  // Start from the solenoidal part of the sinusoid (a discretely divergence-free mode).
  sinusoidal_force(g, m, fx, fy);
  discrete_solution(g, m, 0.0, 1.0, 0.0, vx, vy);
  const double qx = kTwoPi * m.mx / g.L, qy = kTwoPi * m.my / g.L, h = g.h;
  const double lap =
      4 / (h * h) * (std::pow(std::sin(qx * h / 2), 2) + std::pow(std::sin(qy * h / 2), 2));
  const double factor = (1 / dt) / (1 / dt + nu * lap + beta);
  ex = vx;
  ey = vy;
  const int steps = 20;
  for (int n = 0; n < steps; ++n) solver.solve(zero, zero, dt, vx, vy, p);
  const double expected = std::pow(factor, steps);
  for (std::size_t i = 0; i < g.size(); ++i) {
    ex[i] *= expected;
    ey[i] *= expected;
  }
  EXPECT_LT(max_diff(vx, ex) / expected, 1e-11);
  EXPECT_LT(max_diff(vy, ey) / expected, 1e-11);
}

TEST(FlowSolver, TransientApproachesTheStokesLimit) {
  const Grid g(32, 16.0);
  FlowSolver transient(g, FlowSolver::Model::transient, 1.0, 0.05, 1.0);
  FlowSolver stokes(g, FlowSolver::Model::stokes, 1.0, 0.05, 1.0);
  Field fx(g), fy(g), vx(g), vy(g), p(g), sx(g), sy(g);
  sinusoidal_force(g, {1, 1}, fx, fy);
  stokes.solve(fx, fy, 0.0, sx, sy, p);
  for (int n = 0; n < 400; ++n) transient.solve(fx, fy, 0.5, vx, vy, p);
  EXPECT_LT(max_diff(vx, sx) / sx.max_abs(), 1e-8);
}

TEST(FlowSolver, PlansAreMadeOnceAtConstruction) {
  const Grid g(32, 16.0);
  const long before = Fft2d::plans_created();
  FlowSolver solver(g, FlowSolver::Model::transient, 1.0, 0.05, 1.0);
  const long made = Fft2d::plans_created() - before;
  Field f(g), vx(g), vy(g), p(g);
  for (int n = 0; n < 5; ++n) solver.solve(f, f, 0.1, vx, vy, p);
  EXPECT_EQ(Fft2d::plans_created() - before, made);
  EXPECT_EQ(solver.solves(), 5);
}

// A cell-like force: an outward normal push on a ring of radius 3 um that is stronger at the
// front (+x), so that it has a net force along +x as a polarised protrusion does; zero beyond
// 5 um of the box centre.
void front_loaded_ring(const Grid& g, Field& fx, Field& fy) {
  const double c = 0.5 * g.L;
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double x = g.x(ix) - c, y = g.y(iy) - c, r = std::hypot(x, y);
      const double band = r < 5 ? std::exp(-std::pow((r - 3) / 0.4, 2)) : 0.0;
      const double push = band * (1 + x / std::max(r, 1e-12));
      fx.at(ix, iy) = r > 0 ? push * x / r : 0.0;
      fy.at(ix, iy) = r > 0 ? push * y / r : 0.0;
    }
}

TEST(FlowSolver, PaddingIsTheLargerBoxsSolveOnTheBox) {
  // The padded solve is, by construction, the solve in the box `padding` times as wide with
  // the force in its first block: the same FFT sizes on the same numbers.
  const Grid g(32, 16.0), big(96, 48.0);
  const double nu = 1.0, beta = 0.05, rho = 1.5;
  FlowSolver padded(g, FlowSolver::Model::stokes, nu, beta, rho, {.padding = 3});
  FlowSolver large(big, FlowSolver::Model::stokes, nu, beta, rho);
  EXPECT_EQ(padded.padding(), 3);
  Field fx(g), fy(g), vx(g), vy(g), p(g);
  Field bx(big), by(big), bvx(big), bvy(big), bp(big);
  front_loaded_ring(g, fx, fy);
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      bx.at(ix, iy) = fx.at(ix, iy);
      by.at(ix, iy) = fy.at(ix, iy);
    }
  padded.solve(fx, fy, 0.0, vx, vy, p);
  large.solve(bx, by, 0.0, bvx, bvy, bp);
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      ASSERT_EQ(vx.at(ix, iy), bvx.at(ix, iy)) << ix << "," << iy;
      ASSERT_EQ(vy.at(ix, iy), bvy.at(ix, iy)) << ix << "," << iy;
      ASSERT_EQ(p.at(ix, iy), bp.at(ix, iy)) << ix << "," << iy;
    }
  // A second solve reuses the padded arrays: the force-free pad must still be force-free.
  padded.solve(fx, fy, 0.0, vx, vy, p);
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      ASSERT_EQ(vx.at(ix, iy), bvx.at(ix, iy)) << "second solve " << ix << "," << iy;
      ASSERT_EQ(vy.at(ix, iy), bvy.at(ix, iy)) << "second solve " << ix << "," << iy;
    }
}

TEST(FlowSolver, ThePeriodicImagesOfANetForceChangeItsFlowAsOneOverTheBoxSquared) {
  // Why padding: a force with a net component drives a flow whose pressure part decays only as
  // 1 / r^2, so the velocity at the force differs from the unbounded one by O(1 / L^2) in a
  // periodic box of side L. Padding 2, 4, 8, 16 put the images at 2L ... 16L: successive
  // differences of the central velocity fall by 4 each time (at L itself the screened part,
  // exp(-L / 4.5 um), still adds to it: the 1 -> 2 -> 4 ratio is 4.9).
  const Grid g(32, 16.0);
  Field fx(g), fy(g), vx(g), vy(g), p(g);
  front_loaded_ring(g, fx, fy);
  std::vector<double> centre;
  for (int padding : {1, 2, 4, 8, 16}) {
    FlowSolver solver(g, FlowSolver::Model::stokes, 1.0, 0.05, 1.0, {.padding = padding});
    solver.solve(fx, fy, 0.0, vx, vy, p);
    centre.push_back(vx.at(16, 16));
  }
  for (std::size_t i = 1; i + 2 < centre.size(); ++i) {
    const double ratio = (centre[i] - centre[i + 1]) / (centre[i + 1] - centre[i + 2]);
    EXPECT_NEAR(ratio, 4.0, 0.2) << "padding " << (1 << i) << " to " << (4 << i);
  }
  // ... and that 1 / L^2 part is the uniform flow F / (2 beta L^2): without it the central
  // velocity converges at once (what is left is screened, and a 1 / L^4 remainder).
  const double beta = 0.05, F = fx.sum() * g.h * g.h;
  auto without_uniform = [&](std::size_t i) {
    const double L = g.L * (1 << i);
    return centre[i] - F / (2 * beta * L * L);
  };
  const double unbounded = without_uniform(4);
  EXPECT_NEAR(without_uniform(3), unbounded, 1e-5 * unbounded);
  EXPECT_NEAR(without_uniform(2), unbounded, 3e-5 * unbounded);
  EXPECT_NEAR(without_uniform(1), unbounded, 3e-3 * unbounded);
  // The 16 um box overstates the unbounded flow at the force by half; its screened images
  // alone by under a tenth.
  EXPECT_GT(centre[0], 1.4 * unbounded);
  EXPECT_LT(std::abs(without_uniform(0) - unbounded), 0.1 * unbounded);
}

TEST(FlowSolver, TheUnboundedMeanRemovesTheImagesUniformFlowExactly) {
  // mean_flow "unbounded" is the periodic solve less F / (2 beta L^2) everywhere, at any
  // padding, and stays discretely divergence-free (a uniform flow has no divergence).
  const Grid g(32, 16.0);
  const double nu = 1.0, beta = 0.05;
  Field fx(g), fy(g), vx(g), vy(g), p(g), ux(g), uy(g), q(g), div(g);
  front_loaded_ring(g, fx, fy);
  for (int padding : {1, 2}) {
    FlowSolver periodic(g, FlowSolver::Model::stokes, nu, beta, 1.0, {.padding = padding});
    FlowSolver unbounded(g, FlowSolver::Model::stokes, nu, beta, 1.0,
                         {.padding = padding, .unbounded_mean = true});
    periodic.solve(fx, fy, 0.0, vx, vy, p);
    unbounded.solve(fx, fy, 0.0, ux, uy, q);
    const double L = g.L * padding;
    const double shift_x = fx.sum() * g.h * g.h / (2 * beta * L * L);
    const double shift_y = fy.sum() * g.h * g.h / (2 * beta * L * L);
    const double scale = vx.max_abs();
    for (std::size_t i = 0; i < g.size(); ++i) {
      ASSERT_NEAR(ux[i], vx[i] - shift_x, 1e-13 * scale) << "padding " << padding;
      ASSERT_NEAR(uy[i], vy[i] - shift_y, 1e-13 * scale) << "padding " << padding;
      ASSERT_NEAR(q[i], p[i], 1e-13 * (p.max_abs() + 1)) << "padding " << padding;
    }
    if (padding == 1) {
      divergence(g, ux, uy, div);
      EXPECT_LT(div.max_abs() * g.h / scale, 1e-14);
    }
  }
  // The transient model: the mean flow obeys dv0/dt = f0 - beta v0 on its own, so after any
  // number of steps from rest the unbounded mean is half the periodic one, and the rest of the
  // field is the same.
  FlowSolver transient_periodic(g, FlowSolver::Model::transient, nu, beta, 1.0);
  FlowSolver transient_unbounded(g, FlowSolver::Model::transient, nu, beta, 1.0,
                                 {.unbounded_mean = true});
  vx.fill(0);
  vy.fill(0);
  ux.fill(0);
  uy.fill(0);
  for (int n = 0; n < 7; ++n) {
    transient_periodic.solve(fx, fy, 3.0, vx, vy, p);
    transient_unbounded.solve(fx, fy, 3.0, ux, uy, q);
  }
  const double mean_periodic = vx.sum() / g.size(), mean_unbounded = ux.sum() / g.size();
  EXPECT_GT(std::abs(mean_periodic), 1e-3 * vx.max_abs());
  EXPECT_NEAR(mean_unbounded, 0.5 * mean_periodic, 1e-12 * vx.max_abs());
  for (std::size_t i = 0; i < g.size(); ++i)
    ASSERT_NEAR(ux[i] - mean_unbounded, vx[i] - mean_periodic, 1e-12 * vx.max_abs());
}

TEST(FlowSolver, PaddingNeedsTheStokesModel) {
  const Grid g(16, 16.0);
  EXPECT_THROW(FlowSolver(g, FlowSolver::Model::transient, 1.0, 0.05, 1.0, {.padding = 2}),
               std::invalid_argument);
  EXPECT_THROW(FlowSolver(g, FlowSolver::Model::stokes, 1.0, 0.05, 1.0, {.padding = 0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace amoeba
