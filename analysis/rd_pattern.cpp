#include "analysis/rd_pattern.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/median.hpp"

namespace amoeba::analysis {
namespace {

double cv(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::infinity();
  double mean = 0, var = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (double x : v) var += (x - mean) * (x - mean);
  const double sd = std::sqrt(var / static_cast<double>(v.size()));
  return mean != 0 ? sd / std::abs(mean) : std::numeric_limits<double>::infinity();
}

double signed_angle(const Vec2& from, const Vec2& to) {
  if (from.squaredNorm() == 0 || to.squaredNorm() == 0) return 0;
  return std::atan2(from.x() * to.y() - from.y() * to.x(), from.dot(to));
}

}  // namespace

PatternFeatures pattern_features(const std::vector<double>& t, const std::vector<Vec2>& p,
                                 const Thresholds& th) {
  PatternFeatures f;
  const std::size_t n = p.size();
  if (n < 2) return f;
  std::vector<double> magnitude(n);
  for (std::size_t k = 0; k < n; ++k) magnitude[k] = p[k].norm();
  for (double m : magnitude) f.mean_magnitude += m;
  f.mean_magnitude /= static_cast<double>(n);
  f.magnitude_cv = cv(magnitude);

  // Rotation: unwrapped patch angle, its net advance and least-squares slope.
  std::vector<double> angle(n, 0.0);
  int forward = 0, backward = 0, slow = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const double d = signed_angle(p[k - 1], p[k]);
    angle[k] = angle[k - 1] + d;
    forward += d > 0;
    backward += d < 0;
    slow += std::abs(d) / (t[k] - t[k - 1]) <= th.static_turn_rate;
  }
  const double steps = static_cast<double>(n - 1);
  f.turns = std::abs(angle.back()) / (2 * std::numbers::pi);
  f.steadiness = (angle.back() >= 0 ? forward : backward) / steps;
  f.static_fraction = slow / steps;
  double tm = 0, am = 0;
  for (std::size_t k = 0; k < n; ++k) {
    tm += t[k];
    am += angle[k];
  }
  tm /= static_cast<double>(n);
  am /= static_cast<double>(n);
  double stt = 0, sta = 0;
  for (std::size_t k = 0; k < n; ++k) {
    stt += (t[k] - tm) * (t[k] - tm);
    sta += (t[k] - tm) * (angle[k] - am);
  }
  const double slope = stt > 0 ? sta / stt : 0;
  f.rotation_period = slope != 0 ? 2 * std::numbers::pi / std::abs(slope) : 0;

  // Oscillation: P projected on the principal axis of its (uncentred) second moment, so that
  // flips between opposite sides become sign changes.
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (const Vec2& q : p) second += q * q.transpose();
  const Vec2 axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(second).eigenvectors().col(1);
  std::vector<double> crossing_t, crossing_magnitude;
  for (std::size_t k = 1; k < n; ++k) {
    const double q0 = p[k - 1].dot(axis), q1 = p[k].dot(axis);
    if ((q0 >= 0) != (q1 >= 0)) {
      const double s = q0 / (q0 - q1);  // linear interpolation of the zero
      crossing_t.push_back(t[k - 1] + s * (t[k] - t[k - 1]));
      crossing_magnitude.push_back(magnitude[k - 1] + s * (magnitude[k] - magnitude[k - 1]));
    }
  }
  f.reversals = static_cast<int>(crossing_t.size());
  std::vector<double> intervals;
  for (std::size_t k = 1; k < crossing_t.size(); ++k)
    intervals.push_back(crossing_t[k] - crossing_t[k - 1]);
  f.reversal_interval_cv =
      intervals.size() >= 2 ? cv(intervals) : std::numeric_limits<double>::infinity();
  const double typical = upper_median(magnitude);
  f.dip_ratio =
      !crossing_magnitude.empty() && typical > 0 ? upper_median(crossing_magnitude) / typical : 1.0;
  if (crossing_t.size() >= 2)
    f.oscillation_period =
        2 * (crossing_t.back() - crossing_t.front()) / static_cast<double>(crossing_t.size() - 1);
  return f;
}

std::vector<Condition> oscillation_conditions(const PatternFeatures& f, const Thresholds& th) {
  return {{"reversals", static_cast<double>(f.reversals),
           static_cast<double>(th.oscillation_min_reversals), true},
          {"reversal_interval_cv", f.reversal_interval_cv, th.oscillation_max_interval_cv, false},
          {"reversal_dip_ratio", f.dip_ratio, th.oscillation_max_dip_ratio, false}};
}

RdPattern detect_rd_pattern(const std::vector<double>& t, const std::vector<Vec2>& p,
                            const Thresholds& th) {
  RdPattern out;
  out.features = pattern_features(t, p, th);
  const PatternFeatures& f = out.features;
  const Condition strong{"mean_polarity", f.mean_magnitude, th.pattern_min_polarity, true};
  auto with_strong = [&](std::vector<Condition> c) {
    c.insert(c.begin(), strong);
    return c;
  };
  out.rules = {
      {"rotation",
       with_strong({{"patch_turns", f.turns, th.rotation_min_turns, true},
                    {"patch_steadiness", f.steadiness, th.rotation_min_steadiness, true},
                    {"polarity_cv", f.magnitude_cv, th.rotation_max_magnitude_cv, false}})},
      {"oscillation", with_strong(oscillation_conditions(f, th))},
      {"polarisation", with_strong({{"patch_static_fraction", f.static_fraction,
                                     th.polarisation_min_static, true}})},
  };
  const Decision d = decide(out.rules);
  // "none" (weak or irregular): its margin is how far the nearest pattern is from holding.
  out.margin = d.matched ? d.margin : -d.margin;
  if (!d.matched) return out;
  out.kind = d.label;
  if (out.kind == "rotation") out.period = f.rotation_period;
  if (out.kind == "oscillation") out.period = f.oscillation_period;
  return out;
}

}  // namespace amoeba::analysis
