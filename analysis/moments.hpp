#pragma once
// Centre of mass and second moments of phi on the periodic box.
#include <vector>

#include "analysis/periodic.hpp"

namespace amoeba::analysis {

struct Moments {
  Vec2 centre = Vec2::Zero();       // box coordinates, in [0, L)^2
  double area = 0;                  // integral of phi
  double elongation = 0;            // E = log2(a/b) of the ellipse with the same second moments
  Vec2 major_axis = Vec2::UnitX();  // unit vector along a
};

// Periodic-safe: the centre is found as the mean of minimum-image offsets from a first guess
// (the circular mean), so a cell straddling the box edge is measured as one piece; the second
// moments are taken about that centre with minimum-image coordinates.
Moments phi_moments(const FieldView& phi);

}  // namespace amoeba::analysis
