#pragma once
// The classifier against a labelled set of real runs: each entry is a classifier series
// (classifier_series.hpp) with the class a person gave it by looking at the run's plots and the
// reason written down. DIR/labels.json:
//   {"runs": [{"series": "FILE.h5", "label": CLASS, "reason": TEXT, ...}, ...]}
#include <string>
#include <vector>

#include "analysis/thresholds.hpp"

namespace amoeba::analysis {

struct LabelledRun {
  std::string series, label, reason;
  std::string predicted, nearest;  // the classifier's class (may be undetermined) and nearest
  double margin = 0;
  double duration = 0;  // s covered by the series
};

struct LabelledCheck {
  std::vector<LabelledRun> runs;
  int agree() const;
  // Markdown: the confusion table (rows: label, columns: classifier) and every disagreement.
  std::string markdown() const;
};

// Throws InputError naming the entry and the rule for a malformed set.
LabelledCheck check_labelled_set(const std::string& dir, const Thresholds& th = {});

}  // namespace amoeba::analysis
