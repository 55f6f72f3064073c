#include "core/confined_diffusion.hpp"

#include <algorithm>

namespace amoeba {

ConfinedOperator::ConfinedOperator(const Grid& g)
    : grid_(g), inv_w_(g), c_east_(g), c_north_(g), diag_(g), q_(g) {}

void ConfinedOperator::rebuild(const Field& w) {
  const Grid& g = grid_;
  const double inv_h2 = 1.0 / (g.h * g.h);
  w_ = &w;
  for (std::size_t i = 0; i < g.size(); ++i) inv_w_[i] = 1.0 / w[i];
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double wc = w.at(ix, iy), we = w.at(g.wrap(ix + 1), iy), wn = w.at(ix, g.wrap(iy + 1));
      c_east_.at(ix, iy) = inv_h2 * 2.0 * wc * we / (wc + we);
      c_north_.at(ix, iy) = inv_h2 * 2.0 * wc * wn / (wc + wn);
    }
  max_rate_ = 0;
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double d = c_east_.at(ix, iy) + c_east_.at(g.wrap(ix - 1), iy) + c_north_.at(ix, iy) +
                       c_north_.at(ix, g.wrap(iy - 1));
      diag_.at(ix, iy) = d;
      max_rate_ = std::max(max_rate_, d * inv_w_.at(ix, iy));
    }
}

void ConfinedOperator::add_apply_q(const Field& q, double D, Field& out) const {
  const Grid& g = grid_;
  const int N = g.N;
  const auto n = static_cast<std::size_t>(N);
  for (int iy = 0; iy < N; ++iy) {
    // Row pointers and the two wrapped end columns keep the inner loop free of index wrapping.
    const double* qs = q.data() + n * g.wrap(iy - 1);
    const double* qc = q.data() + n * iy;
    const double* qn = q.data() + n * g.wrap(iy + 1);
    const double* ce = c_east_.data() + n * iy;
    const double* cn = c_north_.data() + n * iy;
    const double* cs = c_north_.data() + n * g.wrap(iy - 1);
    double* o = out.data() + n * iy;
    // Each face term is the same expression from both of its cells: fluxes cancel exactly.
    auto cell = [&](int ix, int xw, int xe) {
      const double c = qc[ix];
      return ce[ix] * (qc[xe] - c) - ce[xw] * (c - qc[xw]) + cn[ix] * (qn[ix] - c) -
             cs[ix] * (c - qs[ix]);
    };
    o[0] += D * cell(0, N - 1, 1);
    for (int ix = 1; ix < N - 1; ++ix) o[ix] += D * cell(ix, ix - 1, ix + 1);
    o[N - 1] += D * cell(N - 1, N - 2, 0);
  }
}

double ConfinedOperator::apply_shifted(const Field& x, const Field& diag, double D,
                                       Field& out) const {
  const Grid& g = grid_;
  const int N = g.N;
  const auto n = static_cast<std::size_t>(N);
  double curvature = 0;
  for (int iy = 0; iy < N; ++iy) {
    const double* xs = x.data() + n * g.wrap(iy - 1);
    const double* xc = x.data() + n * iy;
    const double* xn = x.data() + n * g.wrap(iy + 1);
    const double* ce = c_east_.data() + n * iy;
    const double* cn = c_north_.data() + n * iy;
    const double* cs = c_north_.data() + n * g.wrap(iy - 1);
    const double* d = diag.data() + n * iy;
    double* o = out.data() + n * iy;
    auto cell = [&](int ix, int xw, int xe) {
      const double c = xc[ix];
      const double k = ce[ix] * (xc[xe] - c) - ce[xw] * (c - xc[xw]) + cn[ix] * (xn[ix] - c) -
                       cs[ix] * (c - xs[ix]);
      o[ix] = d[ix] * c + D * k;
      return c * o[ix];
    };
    curvature += cell(0, N - 1, 1);
    for (int ix = 1; ix < N - 1; ++ix) curvature += cell(ix, ix - 1, ix + 1);
    curvature += cell(N - 1, N - 2, 0);
  }
  return curvature;
}

void ConfinedOperator::add_apply(const Field& C, double D, Field& out) const {
  for (std::size_t i = 0; i < C.size(); ++i) q_[i] = C[i] * inv_w_[i];
  add_apply_q(q_, D, out);
}

}  // namespace amoeba
