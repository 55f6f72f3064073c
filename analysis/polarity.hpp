#pragma once
// The activator polarity vector and the cortex kymograph row.
#include <vector>

#include "analysis/periodic.hpp"

namespace amoeba::analysis {

// P = sum a unit(x - x_c) / sum a with minimum-image offsets from the cell centre x_c: points
// from the centre toward the activator patch, |P| in [0, 1] (1 for a point-like patch).
Vec2 polarity(const FieldView& a, const Vec2& centre);

// The activator sampled around the cortex: `bins` equal angle bins around the centre, each the
// mean of a weighted by the cortex weight 4 phi (1 - phi). One row of a kymograph.
std::vector<double> cortex_profile(const FieldView& phi, const FieldView& a, const Vec2& centre,
                                   int bins);

// First angular Fourier mode of a profile over equal bins, normalised by its mean:
// sum c_j e^{i theta_j} / sum c_j as a vector. Points toward the patch, magnitude in [0, 1].
Vec2 first_angular_mode(const std::vector<double>& profile);

}  // namespace amoeba::analysis
