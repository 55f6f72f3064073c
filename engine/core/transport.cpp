#include "core/transport.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace amoeba {
namespace {

// Upwind-reconstructed value on a face from the four cells around it, qm q0 | q1 q2, for the
// face velocity u and slope factor f = (1 - |u| dt / h) / 2. The cells are mirrored for u < 0
// (a, b, c = q2, q1, q0) so both directions share one van Leer slope: negating both slopes
// negates it exactly, so this equals q1 - f vl(q1 - q0, q2 - q1) bit for bit. Written as
// selects so the loops vectorise (with the flags engine/CMakeLists.txt sets for this file).
inline double face_value(double qm, double q0, double q1, double q2, double u, double f) {
  const bool up = u >= 0;
  const double a = up ? qm : q2, b = up ? q0 : q1, c = up ? q1 : q0;
  const double left = b - a, right = c - b;
  // Van Leer's harmonic slope: zero at extrema, never more than twice either one-sided slope.
  const double prod = left * right;
  const bool smooth = prod > 0;
  const double slope = smooth ? 2.0 * prod / (left + right) : 0.0;
  return b + f * slope;
}

}  // namespace

void face_velocities(const Grid& g, const Field& vx, const Field& vy, Field& u_east,
                     Field& v_north) {
  const std::size_t n = static_cast<std::size_t>(g.N);
  for (int iy = 0; iy < g.N; ++iy) {
    const double* __restrict x = vx.data() + n * iy;
    const double* __restrict y = vy.data() + n * iy;
    const double* __restrict yn = vy.data() + n * g.wrap(iy + 1);
    double* __restrict u = u_east.data() + n * iy;
    double* __restrict v = v_north.data() + n * iy;
    for (std::size_t ix = 0; ix + 1 < n; ++ix) u[ix] = 0.5 * (x[ix] + x[ix + 1]);
    u[n - 1] = 0.5 * (x[n - 1] + x[0]);
    for (std::size_t ix = 0; ix < n; ++ix) v[ix] = 0.5 * (y[ix] + yn[ix]);
  }
}

void add_advection_rhs(const Grid& g, const Field& q, const Field& u_east, const Field& v_north,
                       Field& rhs, double dt) {
  Advector advector(g);
  const Field* in[] = {&q};
  Field* out[] = {&rhs};
  advector.add_rhs(in, u_east, v_north, out, dt);
}

Advector::Advector(const Grid& g)
    : grid_(g),
      n_(static_cast<std::size_t>(g.N)),
      fe_(n_),
      fn_(n_),
      ext_(n_ + 3),
      east_(n_ + 1),
      m1_(n_),
      p1_(n_),
      p2_(n_) {
  for (int i = 0; i < g.N; ++i) {
    m1_[i] = g.wrap(i - 1);
    p1_[i] = g.wrap(i + 1);
    p2_[i] = g.wrap(i + 2);
  }
}

void Advector::reserve(std::size_t fields) {
  if (north_.size() < fields * n_) {
    north_.resize(fields * n_);
    south_.resize(fields * n_);
  }
}

void Advector::add_rhs(std::span<const Field* const> q, const Field& u_east, const Field& v_north,
                       std::span<Field* const> rhs, double dt) {
  const std::size_t n = n_, nf = q.size();
  const int N = grid_.N;
  reserve(nf);
  const double inv_h = 1.0 / grid_.h, dt_h = dt / grid_.h;
  double* __restrict fe = fe_.data();
  double* __restrict fn = fn_.data();
  double* __restrict ext = ext_.data();
  double* __restrict east = east_.data();

  // North fluxes of row iy for every field into out (nf rows of n).
  auto north_fluxes = [&](int iy, double* __restrict out) {
    const double* __restrict v = v_north.data() + n * iy;
    for (std::size_t ix = 0; ix < n; ++ix) fn[ix] = 0.5 * (1.0 - std::abs(v[ix]) * dt_h);
    for (std::size_t k = 0; k < nf; ++k) {
      const double* Q = q[k]->data();
      const double* __restrict r_m = Q + n * m1_[iy];
      const double* __restrict r_0 = Q + n * iy;
      const double* __restrict r_1 = Q + n * p1_[iy];
      const double* __restrict r_2 = Q + n * p2_[iy];
      double* __restrict o = out + n * k;
      for (std::size_t ix = 0; ix < n; ++ix)
        o[ix] = v[ix] * face_value(r_m[ix], r_0[ix], r_1[ix], r_2[ix], v[ix], fn[ix]);
    }
  };

  north_fluxes(N - 1, south_.data());
  for (int iy = 0; iy < N; ++iy) {
    const double* __restrict u = u_east.data() + n * iy;
    for (std::size_t ix = 0; ix < n; ++ix) fe[ix] = 0.5 * (1.0 - std::abs(u[ix]) * dt_h);
    north_fluxes(iy, north_.data());
    for (std::size_t k = 0; k < nf; ++k) {
      // Ghost-padded row: ext[j] = q(j - 1), periodic, j in [0, N + 2].
      const double* __restrict r = q[k]->data() + n * iy;
      ext[0] = r[n - 1];
      std::copy_n(r, n, ext + 1);
      ext[n + 1] = r[0];
      ext[n + 2] = r[p2_[n - 1]];
      // east[ix + 1]: flux through the east face of cell ix; east[0] is the west face of cell 0.
      for (std::size_t ix = 0; ix < n; ++ix)
        east[ix + 1] =
            u[ix] * face_value(ext[ix], ext[ix + 1], ext[ix + 2], ext[ix + 3], u[ix], fe[ix]);
      east[0] = east[n];
      const double* __restrict nk = north_.data() + n * k;
      const double* __restrict sk = south_.data() + n * k;
      double* __restrict out = rhs[k]->data() + n * iy;
      for (std::size_t ix = 0; ix < n; ++ix)
        out[ix] -= inv_h * (east[ix + 1] - east[ix] + nk[ix] - sk[ix]);
    }
    std::swap(north_, south_);
  }
}

double advection_dt_limit(const Grid& g, const Field& u_east, const Field& v_north) {
  const double umax = u_east.max_abs(), vmax = v_north.max_abs();
  if (umax + vmax == 0) return std::numeric_limits<double>::infinity();
  return 0.5 * g.h / (umax + vmax);
}

}  // namespace amoeba
