#pragma once
// Geometry of the periodic box shared by the engine and the analysis (header-only: the analysis
// does not link the solver).
#include <cmath>
#include <cstddef>
#include <vector>

namespace amoeba {

// The shortest periodic image of a displacement d on an axis of length L, in [-L/2, L/2): a
// displacement of exactly half the box maps to -L/2 from either side, so every pair of points
// has one image and the convention does not depend on the sign of d.
inline double min_image(double d, double L) {
  return d - L * std::floor(d / L + 0.5);
}

// A coordinate brought into [0, L).
inline double wrap(double x, double L) {
  return x - L * std::floor(x / L);
}

// Bilinear interpolation between the cell centres of a square periodic N x N field stored
// row-major [iy][ix] on the box [0, L)^2 (cell (ix, iy) at ((ix + 1/2) h, (iy + 1/2) h)).
inline double sample_periodic(const std::vector<double>& f, int N, double L, double x, double y) {
  const double h = L / N;
  const double gx = wrap(x, L) / h - 0.5, gy = wrap(y, L) / h - 0.5;
  const double fx = std::floor(gx), fy = std::floor(gy);
  const double tx = gx - fx, ty = gy - fy;
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  auto at = [&](int i, int j) {
    i = ((i % N) + N) % N;
    j = ((j % N) + N) % N;
    return f[static_cast<std::size_t>(i) + static_cast<std::size_t>(N) * j];
  };
  return (1 - tx) * (1 - ty) * at(ix, iy) + tx * (1 - ty) * at(ix + 1, iy) +
         (1 - tx) * ty * at(ix, iy + 1) + tx * ty * at(ix + 1, iy + 1);
}

}  // namespace amoeba
