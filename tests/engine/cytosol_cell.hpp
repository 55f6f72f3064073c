#pragma once
// A cell-shaped weight with an inhibitor-like sink on one side of the cortex and a uniform
// supply: the problem the cytosol's explicit steppers (ConfinedOperator::subcycle,
// ConfinedOperator::legendre_step) are tested on.
#include <algorithm>
#include <cmath>

#include "core/confined_diffusion.hpp"
#include "core/geometry.hpp"
#include "core/linear_sink.hpp"

namespace amoeba::cytosol_test {

constexpr double kD = 2.879;  // the inhibitor's D (um^2/s)

struct Cell {
  Grid g{32, 16.0};
  Field phi{g};
  Geometry geometry{g, phi};
  ConfinedOperator op{g};
  LinearSink sink{Field(g), Field(g), Field(g)};

  Cell() {
    for (int iy = 0; iy < g.N; ++iy)
      for (int ix = 0; ix < g.N; ++ix) {
        const double r = std::hypot(g.x(ix) - 8.0, g.y(iy) - 8.0);
        phi.at(ix, iy) = 0.5 * (1 - std::tanh((r - 5.0) / (1.0 / 3)));
      }
    geometry.phi_changed();
    op.rebuild(geometry.weight_bulk());
    const Field& wm = geometry.weight_cortex();
    for (std::size_t i = 0; i < g.size(); ++i) {
      // A patch on the right half of the cortex consumes; the cytosol is supplied uniformly.
      sink.rate[i] = g.x(static_cast<int>(i % g.N)) > 8.0 ? 500.0 * wm[i] : 0.0;
      sink.source[i] = 0.2 * geometry.weight_bulk()[i];
    }
  }
  // A non-uniform start inside the cell.
  Field start() const {
    Field C(g);
    const Field& w = geometry.weight_bulk();
    for (int iy = 0; iy < g.N; ++iy)
      for (int ix = 0; ix < g.N; ++ix)
        C.at(ix, iy) =
            w.at(ix, iy) * (1.0 + 0.5 * std::sin(0.7 * g.x(ix)) * std::cos(0.4 * g.y(iy)));
    return C;
  }
  // The explicit limit of the sub-steps, as the diffusion effect takes it.
  double tau_limit() const { return 1.0 / (kD * op.max_rate()); }
};

inline double largest_difference(const Field& a, const Field& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

}  // namespace amoeba::cytosol_test
