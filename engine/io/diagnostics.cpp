#include "io/diagnostics.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/periodic.hpp"

namespace amoeba {

std::vector<double> sample_series(const State& s, double dt, DiagnosticsMemory& memory) {
  const Grid& g = s.grid;
  // Reference point in box coordinates: the previous centre of mass (or the phi-weighted
  // circular mean the first time).
  double ref_x, ref_y;
  if (memory.t < 0) {
    double cx = 0, sx = 0, cy = 0, sy = 0;
    const double k = 2 * M_PI / g.L;
    for (int iy = 0; iy < g.N; ++iy)
      for (int ix = 0; ix < g.N; ++ix) {
        const double p = s.phi.at(ix, iy);
        cx += p * std::cos(k * g.x(ix));
        sx += p * std::sin(k * g.x(ix));
        cy += p * std::cos(k * g.y(iy));
        sy += p * std::sin(k * g.y(iy));
      }
    ref_x = std::atan2(sx, cx) / k;
    ref_y = std::atan2(sy, cy) / k;
  } else {
    ref_x = memory.com[0] - s.origin[0];
    ref_y = memory.com[1] - s.origin[1];
  }
  double m0 = 0, mx = 0, my = 0;
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double p = s.phi.at(ix, iy);
      m0 += p;
      mx += p * min_image(g.x(ix) - ref_x, g.L);
      my += p * min_image(g.y(iy) - ref_y, g.L);
    }
  const double cx = ref_x + mx / m0, cy = ref_y + my / m0;  // box coordinates
  double mxx = 0, myy = 0, mxy = 0, pa = 0, px = 0, py = 0;
  const Field& a = s.C[kActivator];
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double dx = min_image(g.x(ix) - cx, g.L), dy = min_image(g.y(iy) - cy, g.L);
      const double p = s.phi.at(ix, iy);
      mxx += p * dx * dx;
      myy += p * dy * dy;
      mxy += p * dx * dy;
      const double r = std::hypot(dx, dy);
      const double ai = a.at(ix, iy);
      pa += ai;
      if (r > 0) {
        px += ai * dx / r;
        py += ai * dy / r;
      }
    }
  Eigen::Matrix2d moments;
  moments << mxx, mxy, mxy, myy;
  const Eigen::Vector2d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(moments).eigenvalues();
  // Axes of the equivalent ellipse scale with sqrt of the eigenvalues: E = log2(a/b).
  const double elongation = ev[0] > 0 ? 0.5 * std::log2(ev[1] / ev[0]) : 0.0;

  const std::array<double, 2> com{cx + s.origin[0], cy + s.origin[1]};
  std::array<double, 2> unwrapped = com;
  if (memory.t >= 0) {  // continuity: the image nearest the previous centre
    unwrapped[0] = memory.com[0] + min_image(com[0] - memory.com[0], g.L);
    unwrapped[1] = memory.com[1] + min_image(com[1] - memory.com[1], g.L);
  }
  double vel_x = 0, vel_y = 0;
  if (memory.t >= 0 && s.t > memory.t) {
    vel_x = (unwrapped[0] - memory.com[0]) / (s.t - memory.t);
    vel_y = (unwrapped[1] - memory.com[1]) / (s.t - memory.t);
  }
  memory = {unwrapped, s.t};

  std::vector<double> row{s.t, double(s.step), dt, integral(s.phi, g)};
  for (int k = 0; k < kSpecies; ++k) row.push_back(integral(s.C[k], g));
  double max_v = 0;
  if (s.has_velocity())
    for (std::size_t i = 0; i < s.vx.size(); ++i)
      max_v = std::max(max_v, std::hypot(s.vx[i], s.vy[i]));
  const double pnorm = pa > 0 ? 1.0 / pa : 0.0;
  row.insert(row.end(),
             {px * pnorm, py * pnorm, unwrapped[0], unwrapped[1], vel_x, vel_y, elongation, max_v});
  return row;
}

}  // namespace amoeba
