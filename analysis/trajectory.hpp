#pragma once
// The centre-of-mass trajectory: unwrapping across the periodic box, velocity, path measures
// and the turning rate of the velocity.
#include <limits>
#include <vector>

#include "analysis/periodic.hpp"

namespace amoeba::analysis {

// Physical positions (box centre + origin, each known only modulo L) made continuous: each
// step is the minimum-image displacement from the previous sample, so any number of box
// crossings is followed as long as the cell moves less than L/2 between samples.
std::vector<Vec2> unwrap(const std::vector<Vec2>& positions, double L);

// Central differences inside, one-sided at the ends (t strictly increasing, >= 2 samples).
std::vector<Vec2> velocities(const std::vector<double>& t, const std::vector<Vec2>& x);

struct PathMeasures {
  double net_displacement = 0;
  double path_length = 0;
  double straightness = 0;  // net / path, 0 for a cell that did not move
  double mean_speed = 0;
};
PathMeasures path_measures(const std::vector<double>& t, const std::vector<Vec2>& x,
                           const std::vector<Vec2>& v);

struct Turning {
  double mean_rate = 0;      // rad/s, signed (counter-clockwise positive)
  double mean_abs_rate = 0;  // rad/s
  // std / |mean| of the signed rate: infinite when the mean is 0 or nothing turned at all
  double rate_cv = std::numeric_limits<double>::infinity();
  double turns = 0;  // |total signed angle| / 2 pi
};
// Rate of change of the velocity angle between consecutive samples (unwrapped).
Turning turning(const std::vector<double>& t, const std::vector<Vec2>& v);

}  // namespace amoeba::analysis
