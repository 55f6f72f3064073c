#include "analysis/moments.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

#include "input/input_error.hpp"

namespace amoeba::analysis {
namespace {

// Circular mean of the phi distribution along each axis: exact for a symmetric cell and
// always a point inside a compact one, which is all the refinement step needs.
Vec2 circular_mean(const FieldView& phi) {
  const double k = 2 * std::numbers::pi / phi.L;
  double cx = 0, sx = 0, cy = 0, sy = 0;
  for (int iy = 0; iy < phi.N; ++iy)
    for (int ix = 0; ix < phi.N; ++ix) {
      const double w = phi.at(ix, iy);
      const Vec2 x = phi.cell_centre(ix, iy);
      cx += w * std::cos(k * x.x());
      sx += w * std::sin(k * x.x());
      cy += w * std::cos(k * x.y());
      sy += w * std::sin(k * x.y());
    }
  return {wrap(std::atan2(sx, cx) / k, phi.L), wrap(std::atan2(sy, cy) / k, phi.L)};
}

}  // namespace

Moments phi_moments(const FieldView& phi) {
  Moments m;
  const Vec2 guess = circular_mean(phi);
  Vec2 shift = Vec2::Zero();
  for (int iy = 0; iy < phi.N; ++iy)
    for (int ix = 0; ix < phi.N; ++ix) {
      const double w = phi.at(ix, iy);
      m.area += w;
      shift += w * min_image(phi.cell_centre(ix, iy) - guess, phi.L);
    }
  if (!(m.area > 0)) throw InputError("phi has no cell (integral of phi is not positive)");
  shift /= m.area;
  m.centre = {wrap(guess.x() + shift.x(), phi.L), wrap(guess.y() + shift.y(), phi.L)};
  // Finite but huge phi values (a damaged file) overflow the sums: no centre to measure from.
  if (!std::isfinite(m.centre.x()) || !std::isfinite(m.centre.y()) || !std::isfinite(m.area))
    throw InputError("phi has no finite centre of mass (values beyond range)");

  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int iy = 0; iy < phi.N; ++iy)
    for (int ix = 0; ix < phi.N; ++ix) {
      const Vec2 d = min_image(phi.cell_centre(ix, iy) - m.centre, phi.L);
      second += phi.at(ix, iy) * d * d.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(second);
  const double minor = std::max(eig.eigenvalues()(0), 1e-300), major = eig.eigenvalues()(1);
  // The ellipse axes scale as the square roots of the moment eigenvalues.
  m.elongation = 0.5 * std::log2(major / minor);
  m.major_axis = eig.eigenvectors().col(1).normalized();
  const double h = phi.h();
  m.area *= h * h;
  return m;
}

}  // namespace amoeba::analysis
