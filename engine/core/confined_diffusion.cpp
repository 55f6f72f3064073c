#include "core/confined_diffusion.hpp"

#include <algorithm>

namespace amoeba {

ConfinedOperator::ConfinedOperator(const Grid& g)
    : grid_(g),
      inv_w_(g),
      c_east_(g),
      c_north_(g),
      diag_(g),
      q_(g),
      q_next_(g),
      inv_denominator_(g),
      row_(static_cast<std::size_t>(g.N)) {}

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

namespace {

// Each face term is the same expression from both of its cells: fluxes cancel exactly.
inline double confined_cell(std::size_t ix, std::size_t xw, std::size_t xe,
                            const double* __restrict qs, const double* __restrict qc,
                            const double* __restrict qn, const double* __restrict ce,
                            const double* __restrict cn, const double* __restrict cs) {
  const double c = qc[ix];
  return ce[ix] * (qc[xe] - c) - ce[xw] * (c - qc[xw]) + cn[ix] * (qn[ix] - c) -
         cs[ix] * (c - qs[ix]);
}

// One row, the two end columns wrapped; restrict parameters of a real (not inlined) function
// let the interior loop vectorise.
[[gnu::noinline]] void confined_row(std::size_t n, double D, const double* __restrict qs,
                                    const double* __restrict qc, const double* __restrict qn,
                                    const double* __restrict ce, const double* __restrict cn,
                                    const double* __restrict cs, double* __restrict o) {
  if (n == 1) {
    o[0] += D * confined_cell(0, 0, 0, qs, qc, qn, ce, cn, cs);
    return;
  }
  o[0] += D * confined_cell(0, n - 1, 1, qs, qc, qn, ce, cn, cs);
  for (std::size_t ix = 1; ix + 1 < n; ++ix)
    o[ix] += D * confined_cell(ix, ix - 1, ix + 1, qs, qc, qn, ce, cn, cs);
  o[n - 1] += D * confined_cell(n - 1, n - 2, 0, qs, qc, qn, ce, cn, cs);
}

}  // namespace

void ConfinedOperator::add_apply_q(const Field& q, double D, Field& out) const {
  const Grid& g = grid_;
  const auto n = static_cast<std::size_t>(g.N);
  for (int iy = 0; iy < g.N; ++iy)
    confined_row(n, D, q.data() + n * g.wrap(iy - 1), q.data() + n * iy,
                 q.data() + n * g.wrap(iy + 1), c_east_.data() + n * iy, c_north_.data() + n * iy,
                 c_north_.data() + n * g.wrap(iy - 1), out.data() + n * iy);
}

double ConfinedOperator::apply_shifted(const Field& x, const Field& diag, double D,
                                       Field& out) const {
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = diag[i] * x[i];
  add_apply_q(x, D, out);  // the one stencil (vectorised row kernel)
  double curvature = 0;
  for (std::size_t i = 0; i < x.size(); ++i) curvature += x[i] * out[i];
  return curvature;
}

namespace {

// One row of the sub-cycle: the new C and its q = C / w from the row's D L C (lap). A real
// function with restrict parameters so that the loop vectorises.
[[gnu::noinline]] void subcycle_row(std::size_t n, double tau, const double* __restrict lap,
                                    const double* __restrict iw, const double* __restrict rate,
                                    const double* __restrict source,
                                    const double* __restrict inv_den, double* __restrict c,
                                    double* __restrict loss, double* __restrict q) {
  for (std::size_t ix = 0; ix < n; ++ix) {
    const double gain = lap[ix] + source[ix];
    const double lost = rate[ix] * ((c[ix] + tau * gain) * inv_den[ix]);
    c[ix] += tau * (gain - lost);
    loss[ix] += lost;
    q[ix] = c[ix] * iw[ix];
  }
}

[[gnu::noinline]] void subcycle_row_plain(std::size_t n, double tau, const double* __restrict lap,
                                          const double* __restrict iw, double* __restrict c,
                                          double* __restrict q) {
  for (std::size_t ix = 0; ix < n; ++ix) {
    c[ix] += tau * lap[ix];
    q[ix] = c[ix] * iw[ix];
  }
}

}  // namespace

void ConfinedOperator::subcycle(Field& C, double D, double tau, int n, const Field* rate,
                                const Field* source, Field* loss) const {
  const Grid& g = grid_;
  const auto N = static_cast<std::size_t>(g.N);
  const bool sink = rate != nullptr;
  for (std::size_t i = 0; i < C.size(); ++i) q_[i] = C[i] * inv_w_[i];
  if (sink) {
    for (std::size_t i = 0; i < C.size(); ++i) inv_denominator_[i] = 1.0 / (1.0 + tau * (*rate)[i]);
    loss->fill(0);
  }
  double* lap = row_.data();
  for (int j = 0; j < n; ++j) {
    for (int iy = 0; iy < g.N; ++iy) {
      const std::size_t r = N * static_cast<std::size_t>(iy);
      std::fill_n(lap, N, 0.0);
      confined_row(N, D, q_.data() + N * g.wrap(iy - 1), q_.data() + r,
                   q_.data() + N * g.wrap(iy + 1), c_east_.data() + r, c_north_.data() + r,
                   c_north_.data() + N * g.wrap(iy - 1), lap);
      if (sink)
        subcycle_row(N, tau, lap, inv_w_.data() + r, rate->data() + r, source->data() + r,
                     inv_denominator_.data() + r, C.data() + r, loss->data() + r,
                     q_next_.data() + r);
      else
        subcycle_row_plain(N, tau, lap, inv_w_.data() + r, C.data() + r, q_next_.data() + r);
    }
    std::swap(q_, q_next_);
  }
  if (sink) {
    const double mean = 1.0 / n;
    for (std::size_t i = 0; i < C.size(); ++i) (*loss)[i] *= mean;
  }
}

void ConfinedOperator::add_apply(const Field& C, double D, Field& out) const {
  for (std::size_t i = 0; i < C.size(); ++i) q_[i] = C[i] * inv_w_[i];
  add_apply_q(q_, D, out);
}

}  // namespace amoeba

namespace amoeba {
namespace {

// One row of RKL2 stage j >= 2 from the row's D L Y_{j-1} (lap): the stage value, its loss
// recurrence and its q = Y / w. Without a sink the rate, source and loss arrays are not read.
template <bool kSink>
[[gnu::noinline]] void legendre_row(std::size_t n, double mu, double nu, double mt, double gt,
                                    const double* __restrict lap, const double* __restrict iw,
                                    const double* __restrict rate, const double* __restrict source,
                                    const double* __restrict y1, const double* __restrict y2,
                                    const double* __restrict y0, const double* __restrict m0,
                                    const double* __restrict l1, const double* __restrict l2,
                                    double* __restrict y, double* __restrict l,
                                    double* __restrict q) {
  const double keep = 1.0 - mu - nu;
  for (std::size_t ix = 0; ix < n; ++ix) {
    double m = lap[ix];
    if constexpr (kSink) {
      const double lost = rate[ix] * y1[ix];
      m += source[ix] - lost;
      l[ix] = mu * l1[ix] + nu * l2[ix] + mt * lost + gt * (rate[ix] * y0[ix]);
    }
    y[ix] = mu * y1[ix] + nu * y2[ix] + keep * y0[ix] + mt * m + gt * m0[ix];
    q[ix] = y[ix] * iw[ix];
  }
}

}  // namespace

void ConfinedOperator::legendre_step(Field& C, double D, double dt, const LegendreStages& st,
                                     const Field* rate, const Field* source, Field* loss) const {
  const Grid& g = grid_;
  const auto N = static_cast<std::size_t>(g.N);
  const bool sink = rate != nullptr;
  if (y0_.empty())
    for (Field* f : {&y0_, &m0_, &ya_, &yb_, &yc_, &la_, &lb_, &lc_, &zero_}) *f = Field(g);
  double* lap = row_.data();
  auto stencil_row = [&](const Field& q, int iy) {
    const std::size_t r = N * static_cast<std::size_t>(iy);
    std::fill_n(lap, N, 0.0);
    confined_row(N, D, q.data() + N * g.wrap(iy - 1), q.data() + r, q.data() + N * g.wrap(iy + 1),
                 c_east_.data() + r, c_north_.data() + r, c_north_.data() + N * g.wrap(iy - 1),
                 lap);
  };
  // Stage 0 and 1: M(Y_0) and Y_1 = Y_0 + mu~_1 dt M(Y_0).
  y0_ = C;
  for (std::size_t i = 0; i < C.size(); ++i) q_[i] = C[i] * inv_w_[i];
  const double mt1 = st.mu_tilde[1] * dt;
  for (int iy = 0; iy < g.N; ++iy) {
    stencil_row(q_, iy);
    const std::size_t r = N * static_cast<std::size_t>(iy);
    for (std::size_t ix = 0; ix < N; ++ix) {
      const std::size_t i = r + ix;
      double m = lap[ix];
      if (sink) {
        const double lost = (*rate)[i] * y0_[i];
        m += (*source)[i] - lost;
        la_[i] = mt1 * lost;
      }
      m0_[i] = m;
      ya_[i] = y0_[i] + mt1 * m;
      q_next_[i] = ya_[i] * inv_w_[i];
    }
  }
  std::swap(q_, q_next_);
  // Stages 2..s on three rotating buffers; Y_{j-2} of stage 2 is Y_0, its loss zero.
  Field *y2 = &y0_, *y1 = &ya_, *y = &yb_, *l2 = &zero_, *l1 = &la_, *l = &lb_;
  Field* spare_y = &yc_;
  Field* spare_l = &lc_;
  for (int j = 2; j <= st.s; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const double mu = st.mu[k], nu = st.nu[k], mt = st.mu_tilde[k] * dt,
                 gt = st.gamma_tilde[k] * dt;
    for (int iy = 0; iy < g.N; ++iy) {
      stencil_row(q_, iy);
      const std::size_t r = N * static_cast<std::size_t>(iy);
      if (sink)
        legendre_row<true>(N, mu, nu, mt, gt, lap, inv_w_.data() + r, rate->data() + r,
                           source->data() + r, y1->data() + r, y2->data() + r, y0_.data() + r,
                           m0_.data() + r, l1->data() + r, l2->data() + r, y->data() + r,
                           l->data() + r, q_next_.data() + r);
      else
        legendre_row<false>(N, mu, nu, mt, gt, lap, inv_w_.data() + r, nullptr, nullptr,
                            y1->data() + r, y2->data() + r, y0_.data() + r, m0_.data() + r, nullptr,
                            nullptr, y->data() + r, nullptr, q_next_.data() + r);
    }
    std::swap(q_, q_next_);
    // Rotate: Y_{j-2} is no longer needed (unless it is Y_0 or the zero loss, kept apart).
    Field* old_y = y2 == &y0_ ? spare_y : y2;
    Field* old_l = l2 == &zero_ ? spare_l : l2;
    y2 = y1;
    y1 = y;
    y = old_y;
    l2 = l1;
    l1 = l;
    l = old_l;
  }
  C = *y1;
  if (sink) {
    const double inv_dt = 1.0 / dt;
    for (std::size_t i = 0; i < C.size(); ++i) (*loss)[i] = (*l1)[i] * inv_dt;
  }
}

int ConfinedOperator::legendre_stage_count_for(double D, double dt, const Field* rate,
                                               double safety) const {
  const double lambda = 2.0 * D * max_rate_ + (rate ? rate->max() : 0.0);
  return legendre_stage_count(0.5 * dt * lambda / safety);
}

}  // namespace amoeba
