#include "analysis/trajectory.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace amoeba::analysis {

std::vector<Vec2> unwrap(const std::vector<Vec2>& positions, double L) {
  std::vector<Vec2> out(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k)
    out[k] =
        k == 0 ? positions[0] : Vec2(out[k - 1] + min_image(positions[k] - positions[k - 1], L));
  return out;
}

std::vector<Vec2> velocities(const std::vector<double>& t, const std::vector<Vec2>& x) {
  const std::size_t n = x.size();
  std::vector<Vec2> v(n, Vec2::Zero());
  if (n < 2) return v;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k == 0 ? 0 : k - 1, hi = k + 1 == n ? n - 1 : k + 1;
    v[k] = (x[hi] - x[lo]) / (t[hi] - t[lo]);
  }
  return v;
}

PathMeasures path_measures(const std::vector<double>& t, const std::vector<Vec2>& x,
                           const std::vector<Vec2>& v) {
  PathMeasures m;
  if (x.size() < 2) return m;
  for (std::size_t k = 1; k < x.size(); ++k) m.path_length += (x[k] - x[k - 1]).norm();
  m.net_displacement = (x.back() - x.front()).norm();
  m.straightness = m.path_length > 0 ? m.net_displacement / m.path_length : 0.0;
  // Time-weighted mean of |v| (trapezoid), so an irregular last sample does not dominate.
  double integral = 0;
  for (std::size_t k = 1; k < v.size(); ++k)
    integral += 0.5 * (v[k].norm() + v[k - 1].norm()) * (t[k] - t[k - 1]);
  m.mean_speed = integral / (t.back() - t.front());
  return m;
}

Turning turning(const std::vector<double>& t, const std::vector<Vec2>& v) {
  Turning out;
  std::vector<double> rates;
  double total = 0, duration = 0;
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (v[k].squaredNorm() == 0 || v[k - 1].squaredNorm() == 0) continue;  // no direction
    // Signed angle from v[k-1] to v[k], in (-pi, pi].
    const double dtheta =
        std::atan2(v[k - 1].x() * v[k].y() - v[k - 1].y() * v[k].x(), v[k - 1].dot(v[k]));
    const double dt = t[k] - t[k - 1];
    rates.push_back(dtheta / dt);
    total += dtheta;
    duration += dt;
  }
  if (rates.empty() || duration <= 0) return out;
  out.mean_rate = total / duration;
  double abs_sum = 0, var = 0;
  for (double r : rates) {
    abs_sum += std::abs(r);
    var += (r - out.mean_rate) * (r - out.mean_rate);
  }
  out.mean_abs_rate = abs_sum / rates.size();
  const double sd = std::sqrt(var / rates.size());
  out.rate_cv =
      out.mean_rate != 0 ? sd / std::abs(out.mean_rate) : std::numeric_limits<double>::infinity();
  out.turns = std::abs(total) / (2 * std::numbers::pi);
  return out;
}

}  // namespace amoeba::analysis
