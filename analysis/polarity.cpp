#include "analysis/polarity.hpp"

#include <cmath>
#include <numbers>

namespace amoeba::analysis {

Vec2 polarity(const FieldView& a, const Vec2& centre) {
  Vec2 sum = Vec2::Zero();
  double total = 0;
  const double tiny = 1e-9 * a.h();
  for (int iy = 0; iy < a.N; ++iy)
    for (int ix = 0; ix < a.N; ++ix) {
      const double w = a.at(ix, iy);
      const Vec2 d = min_image(a.cell_centre(ix, iy) - centre, a.L);
      const double r = d.norm();
      total += w;
      if (r > tiny) sum += w * d / r;  // the centre cell has no direction
    }
  return total > 0 ? Vec2(sum / total) : Vec2::Zero();
}

std::vector<double> cortex_profile(const FieldView& phi, const FieldView& a, const Vec2& centre,
                                   int bins) {
  std::vector<double> weighted(bins, 0.0), weight(bins, 0.0);
  for (int iy = 0; iy < phi.N; ++iy)
    for (int ix = 0; ix < phi.N; ++ix) {
      const double w = cortex_weight(phi.at(ix, iy));
      if (w <= 0) continue;
      const Vec2 d = min_image(phi.cell_centre(ix, iy) - centre, phi.L);
      const double theta = std::atan2(d.y(), d.x()) + std::numbers::pi;  // [0, 2 pi]
      if (!(theta >= 0)) continue;  // NaN from a non-finite centre: no bin (was an index < 0)
      const int b = std::min(bins - 1, static_cast<int>(theta / (2 * std::numbers::pi) * bins));
      weighted[b] += w * a.at(ix, iy);
      weight[b] += w;
    }
  for (int b = 0; b < bins; ++b) weighted[b] = weight[b] > 0 ? weighted[b] / weight[b] : 0.0;
  return weighted;
}

Vec2 first_angular_mode(const std::vector<double>& profile) {
  const int bins = static_cast<int>(profile.size());
  Vec2 sum = Vec2::Zero();
  double total = 0;
  for (int b = 0; b < bins; ++b) {
    // Bin b of cortex_profile covers angles starting at -pi.
    const double theta = -std::numbers::pi + (b + 0.5) * 2 * std::numbers::pi / bins;
    sum += profile[b] * Vec2(std::cos(theta), std::sin(theta));
    total += profile[b];
  }
  return total > 0 ? Vec2(sum / total) : Vec2::Zero();
}

}  // namespace amoeba::analysis
