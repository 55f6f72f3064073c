#pragma once
// The settled reaction-diffusion pattern of the cortex, detected from a time series of the
// patch vector (the first angular mode of the cortex activator, or the polarity vector):
//   rotation     - the patch angle advances steadily, |P| roughly steady;
//   oscillation  - the patch flips between opposite sides at regular intervals, |P| dipping at
//                  each flip (sign changes of P projected on its principal axis);
//   polarisation - |P| large and the patch direction static;
//   none         - |P| small, or none of the above.
#include <optional>
#include <string>
#include <vector>

#include "analysis/periodic.hpp"
#include "analysis/rule.hpp"
#include "analysis/thresholds.hpp"

namespace amoeba::analysis {

struct PatternFeatures {
  double mean_magnitude = 0;        // mean |P|
  double magnitude_cv = 0;          // std / mean of |P|
  double turns = 0;                 // |net advance of the patch angle| / 2 pi
  double steadiness = 0;            // fraction of steps advancing in the net direction
  double rotation_period = 0;       // 2 pi / |least-squares slope of the unwrapped angle|
  int reversals = 0;                // sign changes of P projected on its principal axis
  double reversal_interval_cv = 0;  // std / mean of the time between reversals
  double dip_ratio = 1;             // median |P| at the reversals / median |P|
  double oscillation_period = 0;    // two reversal intervals, from first to last reversal
  double static_fraction = 0;       // fraction of steps turning slower than static_turn_rate
};

struct RdPattern {
  std::string kind = "none";     // rotation | oscillation | polarisation | none
  std::optional<double> period;  // s, for rotation and oscillation
  double margin = 0;
  PatternFeatures features;
  std::vector<Rule> rules;
};

PatternFeatures pattern_features(const std::vector<double>& t, const std::vector<Vec2>& p,
                                 const Thresholds& th);

// The oscillation conditions also decide the alternating runner, so they live in one place.
std::vector<Condition> oscillation_conditions(const PatternFeatures& f, const Thresholds& th);

RdPattern detect_rd_pattern(const std::vector<double>& t, const std::vector<Vec2>& p,
                            const Thresholds& th);

}  // namespace amoeba::analysis
