#pragma once
// The periodic N x N grid of side L: cell-centred, x fastest, index = ix + N * iy.
#include <cstddef>
#include <stdexcept>

namespace amoeba {

struct Grid {
  int N = 0;
  double L = 0;
  double h = 0;

  Grid() = default;
  Grid(int n, double l) : N(n), L(l), h(l / n) {
    if (n <= 0 || !(l > 0)) throw std::invalid_argument("Grid: N and L must be positive");
  }

  std::size_t size() const { return static_cast<std::size_t>(N) * static_cast<std::size_t>(N); }
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(ix) +
           static_cast<std::size_t>(N) * static_cast<std::size_t>(iy);
  }
  // Periodic wrap for neighbour offsets of at most one box length.
  int wrap(int i) const { return i < 0 ? i + N : (i >= N ? i - N : i); }
  double x(int ix) const { return (ix + 0.5) * h; }
  double y(int iy) const { return (iy + 0.5) * h; }
  double cell_area() const { return h * h; }
};

}  // namespace amoeba
