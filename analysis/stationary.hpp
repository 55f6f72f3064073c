#pragma once
// The paper's definition of a stationary cell: the trajectory of the centre stays inside the
// cell (phi >= 1/2) in every snapshot.
#include <vector>

#include "analysis/periodic.hpp"

namespace amoeba::analysis {

// Smallest phi, interpolated at every trajectory point (physical, unwrapped coordinates), in
// the snapshot whose box corner is at `origin`.
double min_phi_on_trajectory(const FieldView& phi, const Vec2& origin,
                             const std::vector<Vec2>& trajectory);

}  // namespace amoeba::analysis
