#pragma once
// The flow in the co-moving frame of the cell, split with the level set into its cortical part
// (weighted by the cortex weight 4 phi (1 - phi)) and its cytosolic part (phi > 1/2).
#include "analysis/periodic.hpp"

namespace amoeba::analysis {

struct FlowSplit {
  double cortical = 0;   // sum w |v - V| / sum w
  double cytosolic = 0;  // mean |v - V| over phi > 1/2
};

// V is the velocity of the cell's centre of mass.
FlowSplit flow_split(const FieldView& phi, const FieldView& vx, const FieldView& vy,
                     const Vec2& cell_velocity);

}  // namespace amoeba::analysis
