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
  double min() const { return *std::min_element(data_.get(), data_.get() + size_); }
  double max() const { return *std::max_element(data_.get(), data_.get() + size_); }
  double max_abs() const {
    double m = 0;
    for (std::size_t i = 0; i < size_; ++i) m = std::max(m, std::abs(data_[i]));
    return m;
  }

 private:
  static constexpr std::align_val_t kAlign{64};
  struct Deleter {
    void operator()(double* p) const { ::operator delete[](p, kAlign); }
  };
  int n_ = 0;
  std::size_t size_ = 0;
  std::unique_ptr<double[], Deleter> data_;
};

// Integral over the box (sum times cell area).
inline double integral(const Field& f, const Grid& g) { return f.sum() * g.cell_area(); }

}  // namespace amoeba
