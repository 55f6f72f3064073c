#pragma once
// The classifier against a labelled set of real runs: each entry is a classifier series
// (classifier_series.hpp) with the class a person gave it by looking at the run's plots and the
// reason written down. DIR/labels.json:
//   {"split": {"rule": TEXT}, "runs": [{"series": "FILE.h5", "label": CLASS, "reason": TEXT,
//    "set": "tuning" | "held_out", "seen_by": VERSION (optional), "shape": SHAPE (optional),
//    ...}, ...]}
// The tuning set is what thresholds were chosen on (its agreement is in-sample); the held-out
// set was labelled apart and never used to choose one, so only its agreement measures the
// classifier. A held-out run whose disagreements were in view when a later classifier version
// was chosen carries that version in seen_by: from that version on it is no longer held-out
// (it is reported as its own set, kSeenSet), so held-out always means "labelled after this
// version's rules were fixed, or before without shaping them".
#include <string>
#include <vector>

#include "analysis/thresholds.hpp"

namespace amoeba::analysis {

inline constexpr const char* kTuningSet = "tuning";
inline constexpr const char* kHeldOutSet = "held_out";
inline constexpr const char* kSeenSet = "held_out_seen";  // held out, then seen (seen_by)

struct LabelledRun {
  std::string series, label, reason;
  std::string set;      // kTuningSet, kHeldOutSet or (held out, seen_by <= this version) kSeenSet
  std::string seen_by;  // the classifier version chosen with this run's label in view, or ""
  std::string predicted, nearest;  // the classifier's class (may be undetermined) and nearest
  // The class under the other reading of the stationary definition (Thresholds::
  // stationary_literal flipped), for the comparison of the two readings.
  std::string predicted_other_reading;
  double margin = 0;
  double duration = 0;  // s covered by the series
  // The labeller's shape ("" when none was given or it was unsure) and the shape rules' on the
  // series' per-snapshot descriptors ("" for a series written before they were kept).
  std::string shape_label, shape_predicted;
  bool shape_compared() const { return !shape_label.empty() && !shape_predicted.empty(); }
};

struct LabelledCheck {
  std::vector<LabelledRun> runs;
  std::string split_rule;        // how the runs were split, as recorded in the file
  bool literal_reading = false;  // the Thresholds::stationary_literal the runs were classified by
  std::vector<const LabelledRun*> in(const std::string& set) const;
  int agree(const std::string& set) const;
  // Cohen's kappa of label against classifier over one set (undetermined counts as a class
  // of its own); 0 for an empty set.
  double kappa(const std::string& set) const;
  // The same for shapes, over the runs of the set whose shape can be compared.
  std::vector<const LabelledRun*> shapes_in(const std::string& set) const;
  int shape_agree(const std::string& set) const;
  double shape_kappa(const std::string& set) const;
  // Markdown: per set, the agreement, kappa, the confusion table (rows: label, columns:
  // classifier) and every disagreement; the held-out set first, then the seen one, then tuning.
  std::string markdown() const;
  // Markdown: per group of held-out runs (by seen_by; not yet seen) and the tuning set, the
  // runs and how many agree under each reading of the stationary definition.
  std::string readings_markdown() const;
};

// Throws InputError naming the entry and the rule for a malformed set.
LabelledCheck check_labelled_set(const std::string& dir, const Thresholds& th = {});

}  // namespace amoeba::analysis
