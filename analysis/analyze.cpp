#include "analysis/analyze.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/flow_split.hpp"
#include "input/input_error.hpp"
#include "analysis/moments.hpp"
#include "analysis/polarity.hpp"
#include "analysis/run_reader.hpp"
#include "analysis/stationary.hpp"

namespace amoeba::analysis {
namespace {

// Angle bins of the cortex kymograph: fine enough to place a patch to a few degrees.
constexpr int kCortexBins = 64;

// Per-snapshot measurements of the first pass.
struct Sample {
  double t = 0;
  Vec2 centre = Vec2::Zero();  // physical (origin + box centre), wrapped
  Moments moments;
  Vec2 polarity = Vec2::Zero();
  Vec2 patch = Vec2::Zero();  // first angular mode of the cortex activator
};

// The direction the shape is described in: the motion, else the patch, else the long axis.
Vec2 frame_direction(const Vec2& v, const Vec2& p, const Moments& m, double mean_speed,
                     const Thresholds& th) {
  if (mean_speed > 0 && v.norm() >= th.frame_min_speed_fraction * mean_speed) return v.normalized();
  if (p.norm() >= th.pattern_min_polarity) return p.normalized();
  return m.major_axis;
}

}  // namespace

std::size_t min_snapshots(const Thresholds& th) {
  return static_cast<std::size_t>(std::max(th.min_samples, 2));
}

std::size_t window_snapshots(double end, double interval, const Thresholds& th) {
  // Snapshots fall on multiples of the interval (within output-time round-off).
  constexpr double kSlack = 1e-9;
  const double last = std::floor(end / interval + kSlack);
  const double first = std::max(0.0, std::ceil(last - th.window / interval - kSlack));
  return static_cast<std::size_t>(last - first) + 1;
}

AnalysisResult analyze_run(const std::string& path, const Thresholds& th) {
  if (!(th.window > 0)) throw InputError("the window must be a positive number of seconds");
  const RunReader run(path);
  const int N = run.N();
  const double L = run.L();
  const std::vector<double>& times = run.snapshot_times();
  const std::size_t need = min_snapshots(th);
  if (times.size() < need)
    throw InputError("run has " + std::to_string(times.size()) + " snapshots, need at least " +
                     std::to_string(need));

  AnalysisResult result;
  result.status = run.status();
  result.stop_reason = run.stop_reason();
  result.dropped_snapshots = run.dropped_snapshots();
  // Snapshots at or before `until` (a relative 1e-9 slack absorbs output-time round-off).
  const std::size_t end = static_cast<std::size_t>(
      std::upper_bound(times.begin(), times.end(), th.until + 1e-9 * std::abs(th.until)) -
      times.begin());
  if (end < need)
    throw InputError("run has " + std::to_string(end) + " snapshots up to t = " +
                     std::to_string(th.until) + ", need at least " + std::to_string(need));
  result.t1 = times[end - 1];
  result.t0 = std::max(times.front(), result.t1 - th.window);
  const std::size_t first = static_cast<std::size_t>(
      std::lower_bound(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(end),
                       result.t0 - 1e-9 * th.window) -
      times.begin());
  result.t0 = times[first];
  result.samples = end - first;
  if (result.samples < need)
    throw InputError("window holds " + std::to_string(result.samples) +
                     " snapshots, need at least " + std::to_string(need));

  // Pass 1: centre, moments, polarity and cortex patch of every window snapshot.
  std::vector<Sample> samples;
  for (std::size_t i = first; i < end; ++i) {
    const Snapshot s = run.snapshot(i, false);
    Sample m;
    m.t = s.t;
    m.moments = phi_moments(s.phi_view(N, L));
    const FieldView a{s.a, N, L};
    m.centre = s.origin + m.moments.centre;
    m.polarity = polarity(a, m.moments.centre);
    m.patch =
        first_angular_mode(cortex_profile(s.phi_view(N, L), a, m.moments.centre, kCortexBins));
    samples.push_back(m);
  }
  ClassifierSeries& series = result.series;
  std::vector<Vec2> centres;
  double mean_area = 0;
  for (const Sample& m : samples) {
    series.t.push_back(m.t);
    centres.push_back(m.centre);
    series.patch.push_back(m.patch);
    mean_area += m.moments.area / static_cast<double>(samples.size());
  }
  series.centre = unwrap(centres, L);
  series.cell_radius = std::sqrt(mean_area / std::numbers::pi);
  const std::vector<Vec2>& trajectory = series.centre;
  // The class timeline's windows, each with its own trajectory for the stationary test.
  const auto windows = timeline_windows(series.t, th);
  std::vector<std::vector<Vec2>> window_paths;
  for (const auto& [b, e] : windows)
    window_paths.emplace_back(trajectory.begin() + b, trajectory.begin() + e);
  std::vector<double> window_min_phi(windows.size(), 1.0);
  SeriesFeatures features = series_features(series, th);
  const std::vector<Vec2>& v = features.velocity;
  MotilityFeatures& f = result.motility;
  f = features.motility;
  result.rd = features.rd;

  // Pass 2: the snapshot-wide tests that need the whole trajectory or the cell velocity.
  f.min_phi_on_trajectory = 1;
  double cortical = 0, cytosolic = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Snapshot s = run.snapshot(first + k, true);
    const FieldView phi = s.phi_view(N, L);
    f.min_phi_on_trajectory =
        std::min(f.min_phi_on_trajectory, min_phi_on_trajectory(phi, s.origin, trajectory));
    for (std::size_t j = 0; j < windows.size(); ++j)
      if (k >= windows[j].first && k < windows[j].second)
        window_min_phi[j] =
            std::min(window_min_phi[j], min_phi_on_trajectory(phi, s.origin, window_paths[j]));
    const Vec2 direction =
        frame_direction(v[k], samples[k].polarity, samples[k].moments, f.path.mean_speed, th);
    series.shape.push_back(shape_descriptors(phi, samples[k].moments, direction, th));
    if (!s.vx.empty()) {
      const FlowSplit split = flow_split(phi, {s.vx, N, L}, {s.vy, N, L}, v[k]);
      cortical += split.cortical;
      cytosolic += split.cytosolic;
    }
  }
  result.shape = run_shape(series.shape, th, &result.shape_counts);

  series.min_phi_on_trajectory = f.min_phi_on_trajectory;
  result.classification = classify(f, th);
  result.timeline = class_timeline(series, windows, window_min_phi, th);

  Metrics& out = result.metrics;
  out.mean_speed = f.path.mean_speed;
  out.net_displacement = f.path.net_displacement;
  out.path_length = f.path.path_length;
  out.straightness = f.path.straightness;
  out.turning_rate = f.turning.mean_abs_rate;
  out.vacf_first_zero = f.vacf.first_zero;
  const double count = static_cast<double>(samples.size());
  for (const Sample& m : samples) {
    out.mean_elongation += m.moments.elongation / count;
    out.mean_polarity += m.polarity.norm() / count;
  }
  if (run.has_flow()) {
    out.cortical_flow = cortical / count;
    out.cytosolic_flow = cytosolic / count;
  }
  return result;
}

}  // namespace amoeba::analysis
