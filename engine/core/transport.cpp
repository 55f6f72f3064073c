#include "core/transport.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace amoeba {
namespace {

// Van Leer's harmonic slope: zero at extrema, never more than twice either one-sided slope.
inline double van_leer(double left, double right) {
  const double prod = left * right;
  return prod > 0 ? 2.0 * prod / (left + right) : 0.0;
}

// Upwind-reconstructed value on the face between cells c0 (upstream side for u > 0) and c1.
// `courant` is |u| dt / h.
inline double face_value(double qm, double q0, double q1, double q2, double u, double courant) {
  const double f = 0.5 * (1.0 - courant);
  return u >= 0 ? q0 + f * van_leer(q0 - qm, q1 - q0) : q1 - f * van_leer(q1 - q0, q2 - q1);
}

}  // namespace

void face_velocities(const Grid& g, const Field& vx, const Field& vy, Field& u_east,
                     Field& v_north) {
  const int N = g.N;
  for (int iy = 0; iy < N; ++iy) {
    const int yn = g.wrap(iy + 1);
    for (int ix = 0; ix < N; ++ix) {
      const int xe = g.wrap(ix + 1);
      u_east.at(ix, iy) = 0.5 * (vx.at(ix, iy) + vx.at(xe, iy));
      v_north.at(ix, iy) = 0.5 * (vy.at(ix, iy) + vy.at(ix, yn));
    }
  }
}

void add_advection_rhs(const Grid& g, const Field& q, const Field& u_east, const Field& v_north,
                       Field& rhs, double dt) {
  const int N = g.N;
  const auto n = static_cast<std::size_t>(N);
  const double inv_h = 1.0 / g.h, dt_h = dt / g.h;
  // Periodic neighbour offsets, computed once per call instead of a wrap per access.
  std::vector<int> m1(n), p1(n), p2(n);
  for (int i = 0; i < N; ++i) {
    m1[i] = g.wrap(i - 1);
    p1[i] = g.wrap(i + 1);
    p2[i] = g.wrap(i + 2);
  }
  const double* Q = q.data();
  const double* U = u_east.data();
  const double* V = v_north.data();
  // Each face flux once: east fluxes of a row into `east`; north fluxes of the previous row are
  // the south fluxes of this one.
  std::vector<double> east(n), north(n), south(n);
  auto north_fluxes = [&](int iy, std::vector<double>& out) {
    const double* r_m = Q + n * m1[iy];
    const double* r_0 = Q + n * iy;
    const double* r_1 = Q + n * p1[iy];
    const double* r_2 = Q + n * p2[iy];
    const double* v = V + n * iy;
    for (std::size_t ix = 0; ix < n; ++ix)
      out[ix] = v[ix] * face_value(r_m[ix], r_0[ix], r_1[ix], r_2[ix], v[ix], std::abs(v[ix]) * dt_h);
  };
  north_fluxes(N - 1, south);
  for (int iy = 0; iy < N; ++iy) {
    const double* r = Q + n * iy;
    const double* u = U + n * iy;
    for (int ix = 0; ix < N; ++ix)
      east[ix] = u[ix] * face_value(r[m1[ix]], r[ix], r[p1[ix]], r[p2[ix]], u[ix], std::abs(u[ix]) * dt_h);
    north_fluxes(iy, north);
    double* out = rhs.data() + n * iy;
    for (int ix = 0; ix < N; ++ix)
      out[ix] -= inv_h * (east[ix] - east[m1[ix]] + north[ix] - south[ix]);
    std::swap(north, south);
  }
}

double advection_dt_limit(const Grid& g, const Field& u_east, const Field& v_north) {
  const double umax = u_east.max_abs(), vmax = v_north.max_abs();
  if (umax + vmax == 0) return std::numeric_limits<double>::infinity();
  return 0.5 * g.h / (umax + vmax);
}

}  // namespace amoeba
