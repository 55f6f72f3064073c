#pragma once
// Shared by the moving-cell tests: the example motile scene patched per test, and the
// phi = 1/2 contour (every crossing between two neighbouring cells, by linear interpolation).
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "scene/scene.hpp"
#include "scene/simulation.hpp"

namespace amoeba::test {

// The example protrusion scene with `patch` applied on top (JSON merge patch). The bounds in
// the motile tests were derived for sigma0 = 1 and the forward-Euler integrator with explicit
// diffusion, pinned here whatever the example scene uses (a patch may choose otherwise).
inline Scene motile_scene(const nlohmann::json& patch) {
  const std::string dir = std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes";
  std::ifstream in(dir + "/protrusion.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["mechanics"]["sigma0"] = 1.0;
  j["time"] = {{"end", j["time"]["end"]}};
  j["effects"]["diffusion"] = {{"scheme", "explicit"}};
  j.merge_patch(patch);
  return load_scene(j, dir);
}

// Mechanics only, on a 64^2 box of 16 um: no reaction-diffusion, no activator coupling.
inline const nlohmann::json kMechanicsOnly = {{"domain", {{"L", 16.0}, {"N", 64}}},
                                              {"effects",
                                               {{"diffusion", nullptr},
                                                {"reactions", nullptr},
                                                {"advection", nullptr},
                                                {"marangoni", nullptr},
                                                {"protrusion", nullptr},
                                                {"comoving", nullptr}}},
                                              {"mechanics", {{"kC", 0.0}, {"k_sigma", 0.0}}}};

inline void run_until(Simulation& sim, double t_end) {
  while (sim.state().t < t_end - 1e-12) sim.step(sim.next_dt(t_end));
}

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
    s.max_deviation =
        std::max(s.max_deviation, std::abs(std::hypot(p.x - c.x, p.y - c.y) - s.mean));
  return s;
}

}  // namespace amoeba::test
