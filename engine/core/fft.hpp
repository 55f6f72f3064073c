#pragma once
// Real-to-complex 2-D FFT on the periodic grid (FFTW), plans made once per object.
// Plans use FFTW_ESTIMATE: the plan (and hence the round-off) is a pure function of the size,
// so a resumed run in a new process reproduces an uninterrupted one bit for bit. Buffers are
// fftw_malloc'ed, so alignment never changes the chosen codelets either.
// The 2-D transform is done as 1-D passes, rows (r2c / c2r) and columns (c2c on the nkx
// columns of the spectrum, in place): for a batch of rows FFTW_ESTIMATE picks a scalar
// size-N codelet (N = 128: c2r 4x slower than the vectorised plan it picks for one row), so
// each row is executed with a one-row plan (one plan per row-alignment class).
#include <fftw3.h>

#include <complex>
#include <cstddef>
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"

namespace amoeba {

class Fft2d {
 public:
  explicit Fft2d(const Grid& g);
  ~Fft2d();
  Fft2d(const Fft2d&) = delete;
  Fft2d& operator=(const Fft2d&) = delete;

  const Grid& grid() const { return grid_; }
  // Spectrum layout: index kx + nkx() * ky, kx in [0, N/2], ky in [0, N).
  int nkx() const { return grid_.N / 2 + 1; }
  std::size_t spectrum_size() const { return static_cast<std::size_t>(nkx()) * grid_.N; }
  std::complex<double>* spectrum() { return reinterpret_cast<std::complex<double>*>(spec_); }

  void forward(const Field& in);  // in -> spectrum()
  void inverse(Field& out);       // spectrum() -> out, normalised (inverse(forward(f)) == f)
  // The same plans executed on the caller's arrays (FFTW new-array execute: no copies; Field
  // and fftw_malloc alignment agree, checked). out/in hold spectrum_size() values. The inverse
  // is unnormalised (scale by 1 / grid().size()) and destroys `in`, by FFTW's c2r contract.
  void forward(const Field& in, fftw_complex* out);
  void inverse_unnormalised(fftw_complex* in, Field& out);

  // Angular wave numbers of spectrum index (ix, iy).
  double kx(int ix) const;
  double ky(int iy) const;
  // Symbol of the five-point Laplacian, -(4/h^2)(sin^2(kx h/2) + sin^2(ky h/2)) <= 0, so that
  // spectral solves invert exactly the operator the finite differences apply.
  double laplacian_symbol(int ix, int iy) const;
  // The same symbol for every spectrum index, tabulated once (hot loops must not call sin).
  const std::vector<double>& laplacian_symbols() const;

  // Plans ever created in this process: lets tests prove that a scene without spectral work
  // never builds one.
  static long plans_created();

 private:
  Grid grid_;
  double* real_ = nullptr;
  fftw_complex* spec_ = nullptr;
  // Row y uses plan [y % kRowClasses]: row alignment is periodic in y with a period dividing 8.
  static constexpr int kRowClasses = 8;
  std::vector<fftw_plan> row_forward_, row_inverse_;
  fftw_plan column_forward_ = nullptr, column_inverse_ = nullptr;
  mutable std::vector<double> symbols_;
};

}  // namespace amoeba
