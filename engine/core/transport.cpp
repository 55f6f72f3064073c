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
  const double inv_h = 1.0 / g.h, dt_h = dt / g.h;
  auto east_flux = [&](int ix, int iy) {
    const double u = u_east.at(ix, iy);
    return u * face_value(q.at(g.wrap(ix - 1), iy), q.at(ix, iy), q.at(g.wrap(ix + 1), iy),
                          q.at(g.wrap(ix + 2), iy), u, std::abs(u) * dt_h);
  };
  auto north_flux = [&](int ix, int iy) {
    const double v = v_north.at(ix, iy);
    return v * face_value(q.at(ix, g.wrap(iy - 1)), q.at(ix, iy), q.at(ix, g.wrap(iy + 1)),
                          q.at(ix, g.wrap(iy + 2)), v, std::abs(v) * dt_h);
  };
  // Each face flux is computed once: the west flux of a cell is the east flux of the previous
  // cell in the row, the south flux the north flux kept from the previous row.
  std::vector<double> south(static_cast<std::size_t>(N));
  for (int ix = 0; ix < N; ++ix) south[ix] = north_flux(ix, N - 1);
  for (int iy = 0; iy < N; ++iy) {
    double west = east_flux(N - 1, iy);
    for (int ix = 0; ix < N; ++ix) {
      const double east = east_flux(ix, iy), north = north_flux(ix, iy);
      rhs.at(ix, iy) -= inv_h * (east - west + north - south[ix]);
      west = east;
      south[ix] = north;
    }
  }
}

double advection_dt_limit(const Grid& g, const Field& u_east, const Field& v_north) {
  const double umax = u_east.max_abs(), vmax = v_north.max_abs();
  if (umax + vmax == 0) return std::numeric_limits<double>::infinity();
  return 0.5 * g.h / (umax + vmax);
}

}  // namespace amoeba
