#pragma once
// The class along the run: the classifier applied to sliding windows of the analysed span
// (Thresholds::timeline_window s, every timeline_step s), so that a class that changes
// (a runner that starts to turn at 600 s, a stationary cell that drifts off) shows when it
// changes. The rules that decide the run's class do not read it (yet): it is reported beside
// them.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "analysis/classifier_series.hpp"
#include "analysis/thresholds.hpp"

namespace amoeba::analysis {

struct TimelineEntry {
  double t0 = 0, t1 = 0;  // the window, s (first and last snapshot)
  std::string motility_class, nearest_class, rd_pattern;
  double margin = 0;
};

// Index ranges [begin, end) of the windows over snapshot times t: one starting every
// timeline_step s from t.front(), each spanning timeline_window s, none reaching past
// t.back(); a window with fewer than min_samples snapshots is left out. Empty when the span is
// shorter than one window.
std::vector<std::pair<std::size_t, std::size_t>> timeline_windows(const std::vector<double>& t,
                                                                  const Thresholds& th);

// One entry per window; min_phi[j] is the smallest phi met on window j's own trajectory over
// its own snapshots (the literal stationary rule's input, which needs the fields; the
// footprint rule reads the window's centres and the series' cell radius).
std::vector<TimelineEntry> class_timeline(
    const ClassifierSeries& series, const std::vector<std::pair<std::size_t, std::size_t>>& windows,
    const std::vector<double>& min_phi, const Thresholds& th);

}  // namespace amoeba::analysis
