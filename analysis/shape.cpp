#include "analysis/shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace amoeba::analysis {
namespace {

double polygon_area(const std::vector<Vec2>& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * std::abs(twice);
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain.
std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

// Length of the polygon's cut by the line x = s (outermost crossings).
double chord(const std::vector<Vec2>& p, double s) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    if ((a.x() - s) * (b.x() - s) > 0 || a.x() == b.x()) continue;
    const double y = a.y() + (s - a.x()) / (b.x() - a.x()) * (b.y() - a.y());
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return hi > lo ? hi - lo : 0.0;
}

// Coordinates of the points in the orthonormal frame (e, e rotated by +90 degrees).
std::vector<Vec2> in_frame(const std::vector<Vec2>& p, const Vec2& e) {
  std::vector<Vec2> out;
  out.reserve(p.size());
  for (const Vec2& q : p) out.emplace_back(q.dot(e), e.x() * q.y() - e.y() * q.x());
  return out;
}

Vec2 extents(const std::vector<Vec2>& p, double& min_x, double& max_x) {
  double min_y = std::numeric_limits<double>::infinity(), max_y = -min_y;
  min_x = min_y;
  max_x = max_y;
  for (const Vec2& q : p) {
    min_x = std::min(min_x, q.x());
    max_x = std::max(max_x, q.x());
    min_y = std::min(min_y, q.y());
    max_y = std::max(max_y, q.y());
  }
  return {max_x - min_x, max_y - min_y};
}

}  // namespace

std::vector<Vec2> contour(const FieldView& phi, const Vec2& centre, int rays) {
  std::vector<Vec2> out;
  const double step = 0.25 * phi.h(), r_max = 0.5 * phi.L;
  for (int j = 0; j < rays; ++j) {
    const double theta = 2 * std::numbers::pi * j / rays;
    const Vec2 e(std::cos(theta), std::sin(theta));
    double r_cross = 0, previous = phi.sample(centre);
    for (double r = step; r <= r_max; r += step) {
      const double value = phi.sample(centre + r * e);
      if (previous >= 0.5 && value < 0.5)  // keep the outermost inside-to-outside crossing
        r_cross = r - step + (previous - 0.5) / (previous - value) * step;
      previous = value;
    }
    out.push_back(r_cross * e);
  }
  return out;
}

ShapeDescriptors shape_descriptors(const FieldView& phi, const Moments& m, const Vec2& direction,
                                   const Thresholds& th) {
  ShapeDescriptors d;
  d.elongation = m.elongation;
  const std::vector<Vec2> outline = contour(phi, m.centre, th.contour_rays);
  const double area = polygon_area(outline);
  const double hull_area = polygon_area(convex_hull(outline));
  d.solidity = hull_area > 0 ? area / hull_area : 1.0;

  double lo = 0, hi = 0;
  const Vec2 principal = extents(in_frame(outline, m.major_axis), lo, hi);
  d.rectangularity = principal.prod() > 0 ? area / principal.prod() : 0.0;

  const std::vector<Vec2> moving = in_frame(outline, direction.normalized());
  const Vec2 size = extents(moving, lo, hi);  // lo < 0 rear, hi > 0 front
  d.aspect = size.x() > 0 ? size.y() / size.x() : 1.0;
  const double front = chord(moving, 0.5 * hi), rear = chord(moving, 0.5 * lo);
  d.taper = rear > 0 ? front / rear : 1.0;
  d.rear_fullness = size.y() > 0 ? chord(moving, 0.8 * lo) / size.y() : 0.0;
  return d;
}

std::vector<Rule> shape_rules(const ShapeDescriptors& d, const Thresholds& th) {
  const double asymmetry = std::max(d.taper, d.taper > 0 ? 1 / d.taper : 0.0);
  return {
      {"dumbbell", {{"solidity", d.solidity, th.dumbbell_max_solidity, false}}},
      {"keratocyte",
       {{"rear_fullness", d.rear_fullness, th.keratocyte_min_rear_fullness, true},
        {"aspect", d.aspect, th.keratocyte_min_aspect, true}}},
      {"fan",
       {{"taper", d.taper, th.fan_min_taper, true}, {"aspect", d.aspect, th.fan_min_aspect, true}}},
      {"egg", {{"taper_asymmetry", asymmetry, th.egg_min_taper, true}}},
      {"circular", {{"elongation", d.elongation, th.circular_max_elongation, false}}},
      {"stadium",
       {{"rectangularity", d.rectangularity, th.stadium_min_rectangularity, true},
        {"elongation", d.elongation, th.stadium_min_elongation, true}}},
      {"oval", {{"elongation", d.elongation, th.circular_max_elongation, true}}},
  };
}

std::string shape_label(const ShapeDescriptors& d, const Thresholds& th) {
  return decide(shape_rules(d, th)).label;
}

std::string run_shape(const std::vector<ShapeDescriptors>& snapshots, const Thresholds& th,
                      std::map<std::string, int>* counts) {
  std::map<std::string, int> n;
  for (const auto& d : snapshots) ++n[shape_label(d, th)];
  std::string shape;
  int best = -1;
  for (const std::string& label : kShapeLabels) {
    const auto it = n.find(label);
    if (it != n.end() && it->second > best) {
      best = it->second;
      shape = label;
    }
  }
  if (counts) *counts = std::move(n);
  return shape;
}

}  // namespace amoeba::analysis
