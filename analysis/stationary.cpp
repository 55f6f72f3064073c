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

}  // namespace amoeba::analysis
