#include "analysis/stationary.hpp"

#include <algorithm>
#include <limits>

namespace amoeba::analysis {

double min_phi_on_trajectory(const FieldView& phi, const Vec2& origin,
                             const std::vector<Vec2>& trajectory) {
  double m = std::numeric_limits<double>::infinity();
  for (const Vec2& x : trajectory) m = std::min(m, phi.sample(x - origin));  // sample wraps
  return m;
}

double time_inside_min(const std::vector<Vec2>& trajectory, double cell_radius) {
  if (trajectory.empty()) return 1;
  const double r2 = cell_radius * cell_radius;
  std::size_t fewest = trajectory.size();
  for (const Vec2& x : trajectory) {
    std::size_t inside = 0;
    for (const Vec2& c : trajectory) inside += (c - x).squaredNorm() < r2 ? 1 : 0;
    fewest = std::min(fewest, inside);
  }
  return static_cast<double>(fewest) / static_cast<double>(trajectory.size());
}

}  // namespace amoeba::analysis
