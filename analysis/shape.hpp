#pragma once
// Shape descriptors of the phi = 1/2 contour in the frame of the motion (x' along the
// direction of motion, y' across it) and the paper's seven shape labels.
#include <map>
#include <string>
#include <vector>

#include "analysis/moments.hpp"
#include "analysis/periodic.hpp"
#include "analysis/rule.hpp"
#include "analysis/thresholds.hpp"

namespace amoeba::analysis {

inline const std::vector<std::string> kShapeLabels{"circular", "oval",     "egg",       "stadium",
                                                   "fan",      "dumbbell", "keratocyte"};

struct ShapeDescriptors {
  double elongation = 0;      // E = log2(a/b) from the moments of phi
  double solidity = 1;        // contour area / convex-hull area (a waist lowers it)
  double rectangularity = 0;  // area / (extent along a x extent along b): pi/4 for an ellipse
  double aspect = 1;          // width across the motion / length along it
  double taper = 1;           // chord at half the front extent / chord at half the rear extent
  double rear_fullness = 0;   // chord at 0.8 of the rear extent / width (1 for a flat rear)
};

// The outermost phi = 1/2 crossing along `rays` rays from the centre, as offsets from it.
std::vector<Vec2> contour(const FieldView& phi, const Vec2& centre, int rays);

ShapeDescriptors shape_descriptors(const FieldView& phi, const Moments& m, const Vec2& direction,
                                   const Thresholds& th);

// Ordered rules; the first that holds names the shape (oval when nothing more specific does).
std::vector<Rule> shape_rules(const ShapeDescriptors& d, const Thresholds& th);
std::string shape_label(const ShapeDescriptors& d, const Thresholds& th);

// The shape of a run: the most frequent label over its snapshots (ties go to the first in the
// paper's order, kShapeLabels); "" for no snapshot. `counts` (optional) receives every label's
// count.
std::string run_shape(const std::vector<ShapeDescriptors>& snapshots, const Thresholds& th,
                      std::map<std::string, int>* counts = nullptr);

}  // namespace amoeba::analysis
