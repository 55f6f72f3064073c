#include "core/confined_diffusion.hpp"

#include <algorithm>

namespace amoeba {

ConfinedOperator::ConfinedOperator(const Grid& g)
    : grid_(g), w_(g), inv_w_(g), c_east_(g), c_north_(g), diag_(g), q_(g) {}

void ConfinedOperator::rebuild(const Field& w) {
  const Grid& g = grid_;
  const double inv_h2 = 1.0 / (g.h * g.h);
  w_ = w;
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
  for (int iy = 0; iy < N; ++iy) {
    const int ys = g.wrap(iy - 1), yn = g.wrap(iy + 1);
    for (int ix = 0; ix < N; ++ix) {
      const int xw = g.wrap(ix - 1), xe = g.wrap(ix + 1);
      const double qc = q.at(ix, iy);
      // Each face term is the same expression from both of its cells: fluxes cancel exactly.
      const double flux = c_east_.at(ix, iy) * (q.at(xe, iy) - qc) -
                          c_east_.at(xw, iy) * (qc - q.at(xw, iy)) +
                          c_north_.at(ix, iy) * (q.at(ix, yn) - qc) -
                          c_north_.at(ix, ys) * (qc - q.at(ix, ys));
      out.at(ix, iy) += D * flux;
    }
  }
}

void ConfinedOperator::add_apply(const Field& C, double D, Field& out) const {
  for (std::size_t i = 0; i < C.size(); ++i) q_[i] = C[i] * inv_w_[i];
  add_apply_q(q_, D, out);
}

}  // namespace amoeba
