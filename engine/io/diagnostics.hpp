#pragma once
// The per-sample numbers of the time series. The centre of mass is unwrapped: it is taken about
// the previous one with minimum-image offsets, so it stays continuous across the periodic box
// and the co-moving shifts as long as the cell moves less than L/2 between samples.
#include <array>
#include <string>
#include <vector>

#include "core/state.hpp"

namespace amoeba {

// Column order of /timeseries.
inline const std::vector<std::string> kSeriesColumns{
    "t",          "step",       "dt",    "area",  "total_a", "total_c", "total_s",    "total_in",
    "polarity_x", "polarity_y", "com_x", "com_y", "vel_x",   "vel_y",   "elongation", "max_v"};

struct DiagnosticsMemory {
  std::array<double, 2> com{0, 0};  // last unwrapped centre of mass
  double t = -1;                    // its time (< 0: none yet)
};

// One row in kSeriesColumns order; updates `memory`.
std::vector<double> sample_series(const State& s, double dt, DiagnosticsMemory& memory);

}  // namespace amoeba
