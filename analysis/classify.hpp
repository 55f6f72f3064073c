#pragma once
// The five motility classes of the paper, decided by ordered threshold rules over the window:
//   stationary         - the trajectory stays inside the cell: every point of it lies inside the
//                        cell for at least half of the window (stationary.hpp);
//   circular_runner    - the velocity turns round steadily, the VACF oscillates ~ cos(omega tau);
//   persistent_runner  - straight (net / path near 1) and the VACF stays high;
//   alternating_runner - the patch reverses at regular intervals with |P| dipping at each
//                        reversal (an oscillatory RD pattern drives straight episodes and turns);
//   run_and_turn       - a static patch between rare, irregular turns.
// The first rule that holds wins; when none does, the run is `undetermined`: stored with the
// closest rule's class (nearest_class) and its negative margin (see rule.hpp), never plotted
// or counted as that class.
#include <string>
#include <vector>

#include "analysis/rd_pattern.hpp"
#include "analysis/rule.hpp"
#include "analysis/thresholds.hpp"
#include "analysis/trajectory.hpp"
#include "analysis/vacf.hpp"

namespace amoeba::analysis {

struct MotilityFeatures {
  double time_inside_min = 0;        // stationary.hpp: the footprint reading (the rule's input)
  double min_phi_on_trajectory = 0;  // over every snapshot of the window: the literal reading
                                     // (the rule's input with Thresholds::stationary_literal)
  PathMeasures path;
  Turning turning;
  Vacf vacf;
  PatternFeatures pattern;  // of the cortex patch series (also used by the RD pattern)
};

inline constexpr const char* kUndetermined = "undetermined";

struct Classification {
  std::string motility_class;  // the matched rule's class, or kUndetermined
  std::string nearest_class;   // the closest rule's class (= motility_class when matched)
  double margin = 0;
  bool matched = false;
  std::vector<Rule> rules;
};

std::vector<Rule> motility_rules(const MotilityFeatures& f, const Thresholds& th);
// The five classes in the rules' order (the paper's classes; never kUndetermined).
const std::vector<std::string>& motility_classes();
Classification classify(const MotilityFeatures& f, const Thresholds& th);

}  // namespace amoeba::analysis
