#pragma once
// A scalar field on the grid: one contiguous, 64-byte aligned array (FFTW-compatible alignment,
// so that plan choice and hence round-off never depend on where a buffer happened to land).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <new>
#include <numeric>
#include <span>

#include "core/grid.hpp"

namespace amoeba {

class Field {
 public:
  Field() = default;
  explicit Field(const Grid& g, double value = 0.0) : n_(g.N), size_(g.size()) {
    data_.reset(static_cast<double*>(::operator new[](size_ * sizeof(double), kAlign)));
    std::fill_n(data_.get(), size_, value);
  }
  Field(const Field& o) : Field() { *this = o; }
  Field& operator=(const Field& o) {
    if (this == &o) return *this;
    if (size_ != o.size_) {
      n_ = o.n_;
      size_ = o.size_;
      data_.reset(size_ ? static_cast<double*>(::operator new[](size_ * sizeof(double), kAlign))
                        : nullptr);
    }
    std::copy_n(o.data_.get(), size_, data_.get());
    return *this;
  }
  Field(Field&&) noexcept = default;
  Field& operator=(Field&&) noexcept = default;

  std::size_t size() const { return size_; }
  int n() const { return n_; }
  bool empty() const { return size_ == 0; }
  double* data() { return data_.get(); }
  const double* data() const { return data_.get(); }
  double& operator[](std::size_t i) { return data_[i]; }
  double operator[](std::size_t i) const { return data_[i]; }
  double& at(int ix, int iy) { return data_[ix + static_cast<std::size_t>(n_) * iy]; }
  double at(int ix, int iy) const { return data_[ix + static_cast<std::size_t>(n_) * iy]; }
  std::span<double> span() { return {data_.get(), size_}; }
  std::span<const double> span() const { return {data_.get(), size_}; }

  void fill(double v) { std::fill_n(data_.get(), size_, v); }
  double sum() const { return std::accumulate(data_.get(), data_.get() + size_, 0.0); }
  double min() const {
    return reduce(data_[0], [](double m, double x) { return std::min(m, x); });
  }
  double max() const {
    return reduce(data_[0], [](double m, double x) { return std::max(m, x); });
  }
  double max_abs() const {
    return reduce(0.0, [](double m, double x) { return std::max(m, std::abs(x)); });
  }

 private:
  // An order-free reduction (min, max) in four independent register lanes: one accumulator
  // would make every element wait for the previous one.
  template <class Op>
  double reduce(double init, Op op) const {
    const double* __restrict x = data_.get();
    double m0 = init, m1 = init, m2 = init, m3 = init;
    std::size_t i = 0;
    for (; i + 4 <= size_; i += 4) {
      m0 = op(m0, x[i]);
      m1 = op(m1, x[i + 1]);
      m2 = op(m2, x[i + 2]);
      m3 = op(m3, x[i + 3]);
    }
    for (; i < size_; ++i) m0 = op(m0, x[i]);
    return op(op(m0, m1), op(m2, m3));
  }

  static constexpr std::align_val_t kAlign{64};
  struct Deleter {
    void operator()(double* p) const { ::operator delete[](p, kAlign); }
  };
  int n_ = 0;
  std::size_t size_ = 0;
  std::unique_ptr<double[], Deleter> data_;
};

// Minimum, maximum and whether every value is finite, in one pass. A non-finite value makes
// x * 0 NaN (inf and NaN both); min and max are exact in any order, so they run in lanes of a
// GCC/Clang generic vector (two pairs: four independent accumulators, SSE2 min/max on x86),
// which -O2 would not form from a scalar min reduction without -ffinite-math-only. NaNs are
// skipped by the min and max (finite says so).
struct FieldRange {
  double lo, hi;
  bool finite;
};
inline FieldRange scan(const Field& f) {
  using v2 = double __attribute__((vector_size(16)));
  const double* __restrict x = f.data();
  const std::size_t n = f.size();
  v2 z0 = {0, 0}, z1 = z0, lo0 = {x[0], x[0]}, lo1 = lo0, hi0 = lo0, hi1 = lo0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const v2 a = {x[i], x[i + 1]}, b = {x[i + 2], x[i + 3]};
    z0 += a * 0.0;
    z1 += b * 0.0;
    lo0 = a < lo0 ? a : lo0;  // std::min(lo, a), lane-wise
    lo1 = b < lo1 ? b : lo1;
    hi0 = hi0 < a ? a : hi0;  // std::max(hi, a), lane-wise
    hi1 = hi1 < b ? b : hi1;
  }
  double z = z0[0] + z0[1] + z1[0] + z1[1];
  double lo = std::min(std::min(lo0[0], lo0[1]), std::min(lo1[0], lo1[1]));
  double hi = std::max(std::max(hi0[0], hi0[1]), std::max(hi1[0], hi1[1]));
  for (; i < n; ++i) {
    z += x[i] * 0.0;
    lo = std::min(lo, x[i]);
    hi = std::max(hi, x[i]);
  }
  return {lo, hi, z == 0};
}

// Integral over the box (sum times cell area).
inline double integral(const Field& f, const Grid& g) {
  return f.sum() * g.cell_area();
}

}  // namespace amoeba
