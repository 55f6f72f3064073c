#include "analysis/vacf.hpp"

#include <algorithm>

namespace amoeba::analysis {

Vacf vacf(const std::vector<double>& t, const std::vector<Vec2>& v, double max_lag_fraction) {
  Vacf out;
  const std::size_t n = v.size();
  if (n < 2) return out;
  out.lag_step = (t.back() - t.front()) / static_cast<double>(n - 1);
  double power = 0;
  for (const Vec2& u : v) power += u.squaredNorm();
  power /= static_cast<double>(n);
  const std::size_t max_lag = std::clamp<std::size_t>(
      static_cast<std::size_t>(max_lag_fraction * static_cast<double>(n - 1)), 1, n - 1);
  for (std::size_t j = 0; j <= max_lag; ++j) {
    double sum = 0;
    for (std::size_t k = 0; k + j < n; ++k) sum += v[k].dot(v[k + j]);
    out.values.push_back(power > 0 ? sum / static_cast<double>(n - j) / power : (j == 0));
  }
  out.minimum = *std::min_element(out.values.begin(), out.values.end());
  if (power == 0) return out;  // a cell at rest has no correlation time
  for (std::size_t j = 1; j < out.values.size(); ++j)
    if (out.values[j - 1] > 0 && out.values[j] <= 0) {
      const double f = out.values[j - 1] / (out.values[j - 1] - out.values[j]);
      out.first_zero = (static_cast<double>(j - 1) + f) * out.lag_step;
      break;
    }
  return out;
}

}  // namespace amoeba::analysis
