#include "core/fft.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>
#include <numbers>

namespace amoeba {
namespace {
std::atomic<long> g_plans{0};
}

Fft2d::Fft2d(const Grid& g) : grid_(g) {
  real_ = fftw_alloc_real(g.size());
  spec_ = fftw_alloc_complex(spectrum_size());
  if (!real_ || !spec_) throw std::bad_alloc();
  forward_ = fftw_plan_dft_r2c_2d(g.N, g.N, real_, spec_, FFTW_ESTIMATE);
  inverse_ = fftw_plan_dft_c2r_2d(g.N, g.N, spec_, real_, FFTW_ESTIMATE);
  g_plans += 2;
}

Fft2d::~Fft2d() {
  fftw_destroy_plan(forward_);
  fftw_destroy_plan(inverse_);
  fftw_free(real_);
  fftw_free(spec_);
}

void Fft2d::forward(const Field& in) {
  std::copy_n(in.data(), grid_.size(), real_);
  fftw_execute(forward_);
}

void Fft2d::inverse(Field& out) {
  fftw_execute(inverse_);  // destroys spec_, by FFTW's c2r contract
  const double norm = 1.0 / static_cast<double>(grid_.size());
  for (std::size_t i = 0; i < grid_.size(); ++i) out[i] = real_[i] * norm;
}

double Fft2d::kx(int ix) const { return 2 * std::numbers::pi * ix / grid_.L; }

double Fft2d::ky(int iy) const {
  const int m = iy <= grid_.N / 2 ? iy : iy - grid_.N;
  return 2 * std::numbers::pi * m / grid_.L;
}

double Fft2d::laplacian_symbol(int ix, int iy) const {
  const double h = grid_.h;
  const double sx = std::sin(0.5 * kx(ix) * h), sy = std::sin(0.5 * ky(iy) * h);
  return -4.0 / (h * h) * (sx * sx + sy * sy);
}

const std::vector<double>& Fft2d::laplacian_symbols() const {
  if (symbols_.empty()) {
    symbols_.resize(spectrum_size());
    for (int iy = 0; iy < grid_.N; ++iy)
      for (int ix = 0; ix < nkx(); ++ix) symbols_[ix + nkx() * iy] = laplacian_symbol(ix, iy);
  }
  return symbols_;
}

long Fft2d::plans_created() { return g_plans.load(); }

}  // namespace amoeba
