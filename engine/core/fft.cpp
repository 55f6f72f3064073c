#include "core/fft.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>
#include <numbers>
#include <stdexcept>

namespace amoeba {
namespace {
std::atomic<long> g_plans{0};
}

Fft2d::Fft2d(const Grid& g) : grid_(g) {
  real_ = fftw_alloc_real(g.size());
  spec_ = fftw_alloc_complex(spectrum_size());
  if (!real_ || !spec_) throw std::bad_alloc();
  const int N = g.N, nk = nkx();
  for (int y = 0; y < std::min(N, kRowClasses); ++y) {
    double* r = real_ + static_cast<std::size_t>(N) * y;
    fftw_complex* c = spec_ + static_cast<std::size_t>(nk) * y;
    row_forward_.push_back(fftw_plan_dft_r2c_1d(N, r, c, FFTW_ESTIMATE));
    row_inverse_.push_back(fftw_plan_dft_c2r_1d(N, c, r, FFTW_ESTIMATE));
  }
  // Along y: nk transforms of length N, element stride nk, neighbouring columns 1 apart.
  column_forward_ = fftw_plan_many_dft(1, &N, nk, spec_, nullptr, nk, 1, spec_, nullptr, nk, 1,
                                       FFTW_FORWARD, FFTW_ESTIMATE);
  column_inverse_ = fftw_plan_many_dft(1, &N, nk, spec_, nullptr, nk, 1, spec_, nullptr, nk, 1,
                                       FFTW_BACKWARD, FFTW_ESTIMATE);
  g_plans += 2;  // one forward and one inverse transform
}

Fft2d::~Fft2d() {
  for (fftw_plan p : row_forward_) fftw_destroy_plan(p);
  for (fftw_plan p : row_inverse_) fftw_destroy_plan(p);
  fftw_destroy_plan(column_forward_);
  fftw_destroy_plan(column_inverse_);
  fftw_free(real_);
  fftw_free(spec_);
}

void Fft2d::forward(const Field& in) {
  forward(in, spec_);
}

void Fft2d::inverse(Field& out) {
  inverse_unnormalised(spec_, out);
  const double norm = 1.0 / static_cast<double>(grid_.size());
  for (std::size_t i = 0; i < grid_.size(); ++i) out[i] *= norm;
}

// New-array execute is valid only for arrays aligned like the planning ones (it would
// otherwise run codelets the plan did not choose): a Field (64-byte aligned) always is, and
// then so is each of its rows against the planning row of the same class.
static void check_alignment(const double* a, const double* b) {
  if (fftw_alignment_of(const_cast<double*>(a)) != fftw_alignment_of(const_cast<double*>(b)))
    throw std::logic_error("Fft2d: buffer alignment differs from the planning buffers");
}

void Fft2d::forward(const Field& in, fftw_complex* out) {
  check_alignment(in.data(), real_);
  check_alignment(reinterpret_cast<double*>(out), reinterpret_cast<double*>(spec_));
  const std::size_t N = static_cast<std::size_t>(grid_.N), nk = static_cast<std::size_t>(nkx());
  // Out-of-place r2c preserves its input (FFTW's default for r2c), so const is kept.
  double* r = const_cast<double*>(in.data());
  for (std::size_t y = 0; y < N; ++y)
    fftw_execute_dft_r2c(row_forward_[y % kRowClasses], r + N * y, out + nk * y);
  fftw_execute_dft(column_forward_, out, out);
}

void Fft2d::inverse_unnormalised(fftw_complex* in, Field& out) {
  check_alignment(out.data(), real_);
  check_alignment(reinterpret_cast<double*>(in), reinterpret_cast<double*>(spec_));
  const std::size_t N = static_cast<std::size_t>(grid_.N), nk = static_cast<std::size_t>(nkx());
  fftw_execute_dft(column_inverse_, in, in);
  for (std::size_t y = 0; y < N; ++y)  // c2r destroys its input row
    fftw_execute_dft_c2r(row_inverse_[y % kRowClasses], in + nk * y, out.data() + N * y);
}

double Fft2d::kx(int ix) const {
  return 2 * std::numbers::pi * ix / grid_.L;
}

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

long Fft2d::plans_created() {
  return g_plans.load();
}

}  // namespace amoeba
