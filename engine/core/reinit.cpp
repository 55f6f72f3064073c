#include "core/reinit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/geometry.hpp"
#include "core/operators.hpp"

namespace amoeba {
namespace {
// psi saturates about 28 profile widths eps_ok out, where the mobility phi (1 - phi) and hence
// every flux is below 1e-12.
constexpr double kPsiClip = 1e-12;

// The face mobility: a perturbation d phi changes psi by d phi / M, so the explicit diffusion
// coefficient of the update is eps_ok M_face / M_cell. M falls by e^{h / eps_ok} per cell in
// the tails; the harmonic mean keeps that ratio below 2 (an arithmetic mean would not).
inline double harmonic_mean(double a, double b) {
  return 2.0 * a * b / (a + b);
}
}  // namespace

Reinitializer::Reinitializer(const Grid& g, double eps)
    : grid_(g),
      eps_ok_(eps / 6.0),
      psi_(g),
      mobility_(g),
      nx_(g),
      ny_(g),
      east_flux_(g),
      north_flux_(g) {
  if (!(eps > 0)) throw std::invalid_argument("Reinitializer: eps must be positive");
}

double Reinitializer::max_dtau() const {
  return grid_.h * grid_.h / (8.0 * eps_ok_);
}

void Reinitializer::update_psi(const Field& phi) {
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    const double q = std::clamp(phi[i], kPsiClip, 1.0 - kPsiClip);
    psi_[i] = std::log(q / (1.0 - q));
    mobility_[i] = q * (1.0 - q);
  }
}

void Reinitializer::apply(Field& phi, int steps, double dtau) {
  if (steps <= 0) return;
  // The frozen normal: psi is smooth where phi is steep, so its central gradient gives an
  // accurate direction (the flux fields serve as work space here).
  update_psi(phi);
  gradient(grid_, psi_, east_flux_, north_flux_);
  outward_normal(grid_, east_flux_, north_flux_, nx_, ny_);
  const int N = grid_.N;
  const double inv_h = 1.0 / grid_.h, quarter_inv_h = 0.25 / grid_.h;
  for (int s = 0; s < steps; ++s) {
    if (s > 0) update_psi(phi);
    for (int iy = 0; iy < N; ++iy) {
      const int yn = grid_.wrap(iy + 1), ys = grid_.wrap(iy - 1);
      for (int ix = 0; ix < N; ++ix) {
        const int xe = grid_.wrap(ix + 1), xw = grid_.wrap(ix - 1);
        const double m = mobility_.at(ix, iy), q = psi_.at(ix, iy);
        {  // east face, between (ix, iy) and (ix+1, iy)
          const double mf = harmonic_mean(m, mobility_.at(xe, iy));
          const double gx = inv_h * (psi_.at(xe, iy) - q);
          const double gy = quarter_inv_h *
                            (psi_.at(ix, yn) - psi_.at(ix, ys) + psi_.at(xe, yn) - psi_.at(xe, ys));
          const double nx = 0.5 * (nx_.at(ix, iy) + nx_.at(xe, iy));
          const double ny = 0.5 * (ny_.at(ix, iy) + ny_.at(xe, iy));
          east_flux_.at(ix, iy) = -mf * nx * (1.0 + eps_ok_ * (gx * nx + gy * ny));
        }
        {  // north face, between (ix, iy) and (ix, iy+1)
          const double mf = harmonic_mean(m, mobility_.at(ix, yn));
          const double gx = quarter_inv_h *
                            (psi_.at(xe, iy) - psi_.at(xw, iy) + psi_.at(xe, yn) - psi_.at(xw, yn));
          const double gy = inv_h * (psi_.at(ix, yn) - q);
          const double nx = 0.5 * (nx_.at(ix, iy) + nx_.at(ix, yn));
          const double ny = 0.5 * (ny_.at(ix, iy) + ny_.at(ix, yn));
          north_flux_.at(ix, iy) = -mf * ny * (1.0 + eps_ok_ * (gx * nx + gy * ny));
        }
      }
    }
    add_flux_convergence(grid_, east_flux_, north_flux_, dtau, phi);
  }
}

}  // namespace amoeba
