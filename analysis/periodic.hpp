#pragma once
// Periodic-box geometry shared by every analysis step: minimum-image distances, wrapping, and
// bilinear sampling of a cell-centred N x N field stored row-major [iy][ix].
#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace amoeba::analysis {

using Vec2 = Eigen::Vector2d;

// The shortest periodic image of a displacement d in a box of side L: in [-L/2, L/2).
inline double min_image(double d, double L) { return d - L * std::floor(d / L + 0.5); }
inline Vec2 min_image(const Vec2& d, double L) { return {min_image(d.x(), L), min_image(d.y(), L)}; }

// A coordinate brought into [0, L).
inline double wrap(double x, double L) { return x - L * std::floor(x / L); }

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
  double sample(const Vec2& x) const {
    const double gx = wrap(x.x(), L) / h() - 0.5, gy = wrap(x.y(), L) / h() - 0.5;
    const double fx = std::floor(gx), fy = std::floor(gy);
    const double tx = gx - fx, ty = gy - fy;
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    return (1 - tx) * (1 - ty) * at(ix, iy) + tx * (1 - ty) * at(ix + 1, iy) +
           (1 - tx) * ty * at(ix, iy + 1) + tx * ty * at(ix + 1, iy + 1);
  }
};

// The cortex weight of the tanh profile: 4 phi (1 - phi) = |grad phi| 2 eps / 3, peaking at 1
// on the phi = 1/2 contour (smooth, unlike |grad phi| itself once phi was reinitialised).
inline double cortex_weight(double phi) { return 4.0 * phi * (1.0 - phi); }

}  // namespace amoeba::analysis
