#pragma once
// The phi = 1/2 contour as points: every crossing between two neighbouring cells, located by
// linear interpolation. Shared by the tests that measure shapes.
#include <cmath>
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"

namespace amoeba::test {

struct ContourPoint {
  double x, y;
};

inline std::vector<ContourPoint> half_contour(const Grid& g, const Field& phi) {
  std::vector<ContourPoint> out;
  auto cross = [&](double x0, double y0, double x1, double y1, double p0, double p1) {
    if ((p0 - 0.5) * (p1 - 0.5) > 0 || p0 == p1) return;
    const double s = (0.5 - p0) / (p1 - p0);
    out.push_back({x0 + s * (x1 - x0), y0 + s * (y1 - y0)});
  };
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix + 1 < g.N; ++ix) {
      cross(g.x(ix), g.y(iy), g.x(ix + 1), g.y(iy), phi.at(ix, iy), phi.at(ix + 1, iy));
      cross(g.x(iy), g.y(ix), g.x(iy), g.y(ix + 1), phi.at(iy, ix), phi.at(iy, ix + 1));
    }
  return out;
}

// Centre of mass of phi in box coordinates (the cell must not straddle the box edge).
inline ContourPoint centre_of_mass(const Grid& g, const Field& phi) {
  double m = 0, mx = 0, my = 0;
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      m += phi.at(ix, iy);
      mx += phi.at(ix, iy) * g.x(ix);
      my += phi.at(ix, iy) * g.y(iy);
    }
  return {mx / m, my / m};
}

// Radii of the contour about c: their mean and the largest deviation from it.
struct RadiusStats {
  double mean = 0, max_deviation = 0;
};

inline RadiusStats radius_stats(const std::vector<ContourPoint>& pts, ContourPoint c) {
  RadiusStats s;
  for (const auto& p : pts) s.mean += std::hypot(p.x - c.x, p.y - c.y);
  s.mean /= static_cast<double>(pts.size());
  for (const auto& p : pts)
    s.max_deviation = std::max(s.max_deviation, std::abs(std::hypot(p.x - c.x, p.y - c.y) - s.mean));
  return s;
}

}  // namespace amoeba::test
