#include "analysis/timeline.hpp"

#include <algorithm>

#include "analysis/classify.hpp"

namespace amoeba::analysis {

std::vector<std::pair<std::size_t, std::size_t>> timeline_windows(const std::vector<double>& t,
                                                                  const Thresholds& th) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (t.empty() || !(th.timeline_window > 0) || !(th.timeline_step > 0)) return out;
  const double slack = 1e-9 * th.timeline_window;  // output times carry round-off
  for (double start = t.front(); start + th.timeline_window <= t.back() + slack;
       start += th.timeline_step) {
    const auto b = std::lower_bound(t.begin(), t.end(), start - slack);
    const auto e = std::upper_bound(t.begin(), t.end(), start + th.timeline_window + slack);
    if (e - b >= std::max(th.min_samples, 2))
      out.emplace_back(static_cast<std::size_t>(b - t.begin()),
                       static_cast<std::size_t>(e - t.begin()));
  }
  return out;
}

std::vector<TimelineEntry> class_timeline(
    const ClassifierSeries& series, const std::vector<std::pair<std::size_t, std::size_t>>& windows,
    const std::vector<double>& min_phi, const Thresholds& th) {
  std::vector<TimelineEntry> out;
  for (std::size_t j = 0; j < windows.size(); ++j) {
    const auto [b, e] = windows[j];
    ClassifierSeries w;
    w.cell_radius = series.cell_radius;
    w.t.assign(series.t.begin() + b, series.t.begin() + e);
    w.centre.assign(series.centre.begin() + b, series.centre.begin() + e);
    w.patch.assign(series.patch.begin() + b, series.patch.begin() + e);
    SeriesFeatures f = series_features(w, th);
    f.motility.min_phi_on_trajectory = min_phi[j];
    const Classification c = classify(f.motility, th);
    out.push_back(
        {w.t.front(), w.t.back(), c.motility_class, c.nearest_class, f.rd.kind, c.margin});
  }
  return out;
}

}  // namespace amoeba::analysis
