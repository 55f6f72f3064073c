#pragma once
// The normalised velocity autocorrelation function on (nearly) uniform samples.
#include <optional>
#include <vector>

#include "analysis/periodic.hpp"

namespace amoeba::analysis {

struct Vacf {
  double lag_step = 0;               // s: mean sample spacing
  std::vector<double> values;        // C(j lag_step), j = 0..max_lag; C(0) = 1
  std::optional<double> first_zero;  // s: first lag where C crosses zero (interpolated);
                                     // none for a cell at rest
  double minimum = 1;                // min over the lags computed
};

// C(j) = < v_k . v_{k+j} >_k / < |v_k|^2 >_k, lags up to max_lag_fraction of the samples.
// A cell at rest everywhere gives C = 0 beyond lag 0.
Vacf vacf(const std::vector<double>& t, const std::vector<Vec2>& v, double max_lag_fraction);

}  // namespace amoeba::analysis
