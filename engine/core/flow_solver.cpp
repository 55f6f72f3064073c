#include "core/flow_solver.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>

namespace amoeba {

FlowSolver::FlowSolver(const Grid& g, Model model, double nu, double beta, double rho)
    : model_(model), nu_(nu), beta_(beta), rho_(rho), fft_(g), fx_hat_(fft_.spectrum_size()),
      fy_hat_(fft_.spectrum_size()), vx_hat_(fft_.spectrum_size()), vy_hat_(fft_.spectrum_size()) {
  if (!(nu >= 0) || !(beta >= 0) || !(rho > 0))
    throw std::invalid_argument("FlowSolver: need nu >= 0, beta >= 0, rho > 0");
  if (model == Model::stokes && nu == 0 && beta == 0)
    throw std::invalid_argument("FlowSolver: the Stokes model needs nu > 0 or beta > 0");
  const int N = g.N, nkx = fft_.nkx();
  // At the Nyquist index sin(k h) is zero in exact arithmetic; set it so, not to 1e-16.
  auto symbol = [&](double k, int i) { return 2 * i == N ? 0.0 : std::sin(k * g.h) / g.h; };
  kx_.resize(nkx);
  ky_.resize(N);
  for (int i = 0; i < nkx; ++i) kx_[i] = symbol(fft_.kx(i), i);
  for (int i = 0; i < N; ++i) ky_[i] = symbol(fft_.ky(i), i);
  lap_.resize(fft_.spectrum_size());
  for (int iy = 0; iy < N; ++iy)
    for (int ix = 0; ix < nkx; ++ix) lap_[ix + nkx * iy] = -fft_.laplacian_symbol(ix, iy);
}

FlowSolver::Spectrum::Spectrum(std::size_t n) : raw(fftw_alloc_complex(n)) {
  if (!raw) throw std::bad_alloc();
  std::fill_n(data(), n, std::complex<double>(0.0));
}

FlowSolver::Spectrum::~Spectrum() { fftw_free(raw); }

void FlowSolver::inverse(Spectrum& in, Field& out) {
  fft_.inverse_unnormalised(in.raw, out);
  const double norm = 1.0 / static_cast<double>(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] *= norm;
}

void FlowSolver::solve(const Field& fx, const Field& fy, double dt, Field& vx, Field& vy,
                       Field& p) {
  const bool transient = model_ == Model::transient;
  if (transient && !(dt > 0)) throw std::invalid_argument("FlowSolver: transient needs dt > 0");
  fft_.forward(fx, fx_hat_.raw);
  fft_.forward(fy, fy_hat_.raw);
  const double inv_dt = transient ? 1.0 / dt : 0.0;
  if (transient) {
    fft_.forward(vx, vx_hat_.raw);
    fft_.forward(vy, vy_hat_.raw);
  }
  const int N = fft_.grid().N, nkx = fft_.nkx();
  const std::complex<double> minus_i_rho(0.0, -rho_);
  // Results overwrite the work arrays in place: v into vx_hat_/vy_hat_, p into fx_hat_.
  for (int iy = 0; iy < N; ++iy) {
    const double ky = ky_[iy];
    for (int ix = 0; ix < nkx; ++ix) {
      const std::size_t m = ix + static_cast<std::size_t>(nkx) * iy;
      const double kx = kx_[ix];
      std::complex<double> gx = fx_hat_[m], gy = fy_hat_[m];
      if (transient) {
        gx += inv_dt * vx_hat_[m];
        gy += inv_dt * vy_hat_[m];
      }
      const double k2 = kx * kx + ky * ky;
      std::complex<double> pressure = 0.0;
      if (k2 > 0) {
        const std::complex<double> kg = (kx * gx + ky * gy) / k2;
        gx -= kx * kg;
        gy -= ky * kg;
        pressure = minus_i_rho * kg;
      }
      const double denominator = inv_dt + nu_ * lap_[m] + beta_;
      // Only the mean of a drag-free Stokes flow has denominator zero: it is undetermined by
      // the equations; the box is taken at rest on average.
      const double inv = denominator > 0 ? 1.0 / denominator : 0.0;
      vx_hat_[m] = gx * inv;
      vy_hat_[m] = gy * inv;
      fx_hat_[m] = pressure;
    }
  }
  inverse(vx_hat_, vx);
  inverse(vy_hat_, vy);
  inverse(fx_hat_, p);
  ++solves_;
}

}  // namespace amoeba
