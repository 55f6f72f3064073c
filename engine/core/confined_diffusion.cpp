#include "core/confined_diffusion.hpp"

#include <algorithm>

namespace amoeba {

ConfinedOperator::ConfinedOperator(const Grid& g)
    : grid_(g), inv_w_(g), c_east_(g), c_north_(g), diag_(g), q_(g) {}

void ConfinedOperator::rebuild(const Field& w) {
  const Grid& g = grid_;
  const std::size_t n = static_cast<std::size_t>(g.N);
  const double inv_h2 = 1.0 / (g.h * g.h);
  w_ = &w;
  // Row by row, periodic neighbours by row pointers and one wrapped end column (no wrap per
  // access). Row iy's diagonal needs the north faces of row iy - 1, so row 0's comes last.
  auto faces = [&](int iy) {
    const double* __restrict wc = w.data() + n * iy;
    const double* __restrict wn = w.data() + n * g.wrap(iy + 1);
    double* __restrict ce = c_east_.data() + n * iy;
    double* __restrict cn = c_north_.data() + n * iy;
    double* __restrict iw = inv_w_.data() + n * iy;
    for (std::size_t ix = 0; ix + 1 < n; ++ix)
      ce[ix] = inv_h2 * 2.0 * wc[ix] * wc[ix + 1] / (wc[ix] + wc[ix + 1]);
    ce[n - 1] = inv_h2 * 2.0 * wc[n - 1] * wc[0] / (wc[n - 1] + wc[0]);
    for (std::size_t ix = 0; ix < n; ++ix) {
      cn[ix] = inv_h2 * 2.0 * wc[ix] * wn[ix] / (wc[ix] + wn[ix]);
      iw[ix] = 1.0 / wc[ix];
    }
  };
  // Independent maxima per lane: the max is exact in any order.
  double rate[4] = {0, 0, 0, 0};
  auto diagonal = [&](int iy) {
    const double* __restrict ce = c_east_.data() + n * iy;
    const double* __restrict cn = c_north_.data() + n * iy;
    const double* __restrict cs = c_north_.data() + n * g.wrap(iy - 1);
    const double* __restrict iw = inv_w_.data() + n * iy;
    double* __restrict d = diag_.data() + n * iy;
    d[0] = ce[0] + ce[n - 1] + cn[0] + cs[0];
    for (std::size_t ix = 1; ix < n; ++ix) d[ix] = ce[ix] + ce[ix - 1] + cn[ix] + cs[ix];
    std::size_t ix = 0;
    for (; ix + 4 <= n; ix += 4)
      for (std::size_t l = 0; l < 4; ++l) rate[l] = std::max(rate[l], d[ix + l] * iw[ix + l]);
    for (; ix < n; ++ix) rate[0] = std::max(rate[0], d[ix] * iw[ix]);
  };
  faces(0);
  for (int iy = 1; iy < g.N; ++iy) {
    faces(iy);
    diagonal(iy);
  }
  diagonal(0);
  max_rate_ = std::max(std::max(rate[0], rate[1]), std::max(rate[2], rate[3]));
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

void ConfinedOperator::add_apply(const Field& C, double D, Field& out) const {
  for (std::size_t i = 0; i < C.size(); ++i) q_[i] = C[i] * inv_w_[i];
  add_apply_q(q_, D, out);
}

}  // namespace amoeba
