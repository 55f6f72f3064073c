#include "core/flow_solver.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>

namespace amoeba {
namespace {

// One row of modes (interleaved re, im): projection, pressure and the implicit symbol. The
// std::complex expressions written out per component, operation for operation (so the values
// are the same), with selects instead of branches and restrict parameters: the loop vectorises.
template <bool Transient>
[[gnu::noinline]] void project_row(int nkx, double ky, const double* __restrict kxs,
                                   const double* __restrict lap, double inv_dt, double nu,
                                   double beta, double rho, double* __restrict fx,
                                   double* __restrict fy, double* __restrict vx,
                                   double* __restrict vy) {
  for (int ix = 0; ix < nkx; ++ix) {
    const double kx = kxs[ix];
    double gxr = fx[2 * ix], gxi = fx[2 * ix + 1], gyr = fy[2 * ix], gyi = fy[2 * ix + 1];
    if constexpr (Transient) {
      gxr += inv_dt * vx[2 * ix];
      gxi += inv_dt * vx[2 * ix + 1];
      gyr += inv_dt * vy[2 * ix];
      gyi += inv_dt * vy[2 * ix + 1];
    }
    const double k2 = kx * kx + ky * ky;
    const bool has_k = k2 > 0;
    const double kgr = (kx * gxr + ky * gyr) / k2, kgi = (kx * gxi + ky * gyi) / k2;
    gxr = has_k ? gxr - kx * kgr : gxr;
    gxi = has_k ? gxi - kx * kgi : gxi;
    gyr = has_k ? gyr - ky * kgr : gyr;
    gyi = has_k ? gyi - ky * kgi : gyi;
    // pressure = (0 - i rho) * kg, as std::complex multiplies.
    const double pr = has_k ? 0.0 * kgr - (-rho) * kgi : 0.0;
    const double pi = has_k ? 0.0 * kgi + (-rho) * kgr : 0.0;
    const double denominator = inv_dt + nu * lap[ix] + beta;
    // Only the mean of a drag-free Stokes flow has denominator zero: it is undetermined by
    // the equations; the box is taken at rest on average.
    const double inv = denominator > 0 ? 1.0 / denominator : 0.0;
    vx[2 * ix] = gxr * inv;
    vx[2 * ix + 1] = gxi * inv;
    vy[2 * ix] = gyr * inv;
    vy[2 * ix + 1] = gyi * inv;
    fx[2 * ix] = pr;
    fx[2 * ix + 1] = pi;
  }
}

}  // namespace

namespace {

// The fluid's box, after the arguments are checked (before any FFT plan is made).
Grid fluid_grid(const Grid& g, FlowSolver::Model model, double nu, double beta, double rho,
                FlowImages images) {
  if (!(nu >= 0) || !(beta >= 0) || !(rho > 0))
    throw std::invalid_argument("FlowSolver: need nu >= 0, beta >= 0, rho > 0");
  if (model == FlowSolver::Model::stokes && nu == 0 && beta == 0)
    throw std::invalid_argument("FlowSolver: the Stokes model needs nu > 0 or beta > 0");
  if (images.padding < 1) throw std::invalid_argument("FlowSolver: padding must be >= 1");
  if (images.padding > 1 && model != FlowSolver::Model::stokes)
    throw std::invalid_argument("FlowSolver: padding needs the stokes model");
  return images.padding == 1 ? g : Grid(g.N * images.padding, g.L * images.padding);
}

}  // namespace

FlowSolver::FlowSolver(const Grid& g, Model model, double nu, double beta, double rho,
                       FlowImages images)
    : model_(model),
      nu_(nu),
      beta_(beta),
      rho_(rho),
      box_(g),
      images_(images),
      fft_(fluid_grid(g, model, nu, beta, rho, images)),
      fx_hat_(fft_.spectrum_size()),
      fy_hat_(fft_.spectrum_size()),
      vx_hat_(fft_.spectrum_size()),
      vy_hat_(fft_.spectrum_size()) {
  if (images.padding > 1) {
    const Grid& big = fft_.grid();
    fx_pad_ = Field(big);
    fy_pad_ = Field(big);
    vx_pad_ = Field(big);
    vy_pad_ = Field(big);
    p_pad_ = Field(big);
  }
  const Grid& fluid = fft_.grid();
  const int N = fluid.N, nkx = fft_.nkx();
  // At the Nyquist index sin(k h) is zero in exact arithmetic; set it so, not to 1e-16.
  auto symbol = [&](double k, int i) { return 2 * i == N ? 0.0 : std::sin(k * fluid.h) / fluid.h; };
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

FlowSolver::Spectrum::~Spectrum() {
  fftw_free(raw);
}

void FlowSolver::inverse(Spectrum& in, Field& out) {
  fft_.inverse_unnormalised(in.raw, out);
  const double norm = 1.0 / static_cast<double>(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] *= norm;
}

void FlowSolver::to_padded(const Field& in, Field& out) const {
  const auto n = static_cast<std::size_t>(box_.N), m = static_cast<std::size_t>(fft_.grid().N);
  for (std::size_t iy = 0; iy < n; ++iy) std::copy_n(in.data() + n * iy, n, out.data() + m * iy);
}

void FlowSolver::from_padded(const Field& in, Field& out) const {
  const auto n = static_cast<std::size_t>(box_.N), m = static_cast<std::size_t>(fft_.grid().N);
  for (std::size_t iy = 0; iy < n; ++iy) std::copy_n(in.data() + m * iy, n, out.data() + n * iy);
}

void FlowSolver::solve(const Field& fx, const Field& fy, double dt, Field& vx, Field& vy,
                       Field& p) {
  if (images_.padding == 1) {
    solve_fluid(fx, fy, dt, vx, vy, p);
    return;
  }
  to_padded(fx, fx_pad_);
  to_padded(fy, fy_pad_);
  solve_fluid(fx_pad_, fy_pad_, dt, vx_pad_, vy_pad_, p_pad_);
  from_padded(vx_pad_, vx);
  from_padded(vy_pad_, vy);
  from_padded(p_pad_, p);
}

void FlowSolver::solve_fluid(const Field& fx, const Field& fy, double dt, Field& vx, Field& vy,
                             Field& p) {
  const bool transient = model_ == Model::transient;
  if (transient && !(dt > 0)) throw std::invalid_argument("FlowSolver: transient needs dt > 0");
  fft_.forward(fx, fx_hat_.raw);
  fft_.forward(fy, fy_hat_.raw);
  if (images_.unbounded_mean) {  // index 0 is the k = 0 mode
    fx_hat_[0] *= 0.5;
    fy_hat_[0] *= 0.5;
  }
  const double inv_dt = transient ? 1.0 / dt : 0.0;
  if (transient) {
    fft_.forward(vx, vx_hat_.raw);
    fft_.forward(vy, vy_hat_.raw);
  }
  const int N = fft_.grid().N, nkx = fft_.nkx();
  // Results overwrite the work arrays in place: v into vx_hat_/vy_hat_, p into fx_hat_.
  auto row = transient ? &project_row<true> : &project_row<false>;
  for (int iy = 0; iy < N; ++iy) {
    const std::size_t m = static_cast<std::size_t>(nkx) * iy;
    row(nkx, ky_[iy], kx_.data(), lap_.data() + m, inv_dt, nu_, beta_, rho_,
        reinterpret_cast<double*>(fx_hat_.data() + m),
        reinterpret_cast<double*>(fy_hat_.data() + m),
        reinterpret_cast<double*>(vx_hat_.data() + m),
        reinterpret_cast<double*>(vy_hat_.data() + m));
  }
  inverse(vx_hat_, vx);
  inverse(vy_hat_, vy);
  inverse(fx_hat_, p);
  ++solves_;
}

}  // namespace amoeba
