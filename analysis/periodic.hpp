#pragma once
// Periodic-box geometry of the analysis steps, in vectors: minimum-image distances and
// bilinear sampling of a cell-centred N x N field stored row-major [iy][ix]. The scalar
// conventions are the engine's (core/periodic.hpp).
#include <Eigen/Core>

#include <cmath>
#include <vector>

#include "core/periodic.hpp"

namespace amoeba::analysis {

using Vec2 = Eigen::Vector2d;

using amoeba::min_image;
using amoeba::wrap;
inline Vec2 min_image(const Vec2& d, double L) {
  return {min_image(d.x(), L), min_image(d.y(), L)};
}

// A square periodic field on the box [0, L)^2 (box coordinates, before adding the origin).
struct FieldView {
  const std::vector<double>& values;
  int N;
  double L;

  double h() const { return L / N; }
  double at(int ix, int iy) const {
    ix = ((ix % N) + N) % N;
    iy = ((iy % N) + N) % N;
    return values[static_cast<std::size_t>(iy) * N + ix];
  }
  // Cell (ix, iy) sits at ((ix + 1/2) h, (iy + 1/2) h).
  Vec2 cell_centre(int ix, int iy) const { return {(ix + 0.5) * h(), (iy + 0.5) * h()}; }
  // Bilinear interpolation between cell centres, periodic in both directions.
  double sample(const Vec2& x) const { return sample_periodic(values, N, L, x.x(), x.y()); }
};

// The cortex weight of the tanh profile: 4 phi (1 - phi) = |grad phi| 2 eps / 3, peaking at 1
// on the phi = 1/2 contour (smooth, unlike |grad phi| itself once phi was reinitialised).
inline double cortex_weight(double phi) {
  return 4.0 * phi * (1.0 - phi);
}

}  // namespace amoeba::analysis
