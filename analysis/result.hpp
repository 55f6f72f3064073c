#pragma once
// Everything `amoeba analyze` reports for one run: one row of the sweep database. The sweep
// reads the top-level keys of to_json() (classifier_version, motility_class, margin, shape,
// rd_pattern, rd_period, window, metrics, features), so renaming them is a format change.
#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>

#include "analysis/classifier_series.hpp"
#include "analysis/classify.hpp"
#include "analysis/rd_pattern.hpp"
#include "analysis/shape.hpp"
#include "analysis/timeline.hpp"

namespace amoeba::analysis {

struct Metrics {
  double mean_speed = 0;        // um/s
  double net_displacement = 0;  // um
  double path_length = 0;       // um
  double straightness = 0;
  double mean_elongation = 0;             // mean E = log2(a/b)
  double mean_polarity = 0;               // mean |P|
  double turning_rate = 0;                // rad/s, mean |d angle(v) / dt|
  std::optional<double> vacf_first_zero;  // s
  std::optional<double> cortical_flow;    // um/s, co-moving; absent without flow
  std::optional<double> cytosolic_flow;   // um/s, co-moving; absent without flow
};

struct AnalysisResult {
  std::string status;  // the run's status attribute (an unstable run is analysed too)
  std::string stop_reason;
  std::size_t dropped_snapshots = 0;  // broken trailing snapshots of an unstable run
  double t0 = 0, t1 = 0;              // the window
  std::size_t samples = 0;            // snapshots in the window

  Classification classification;
  MotilityFeatures motility;
  RdPattern rd;
  std::string shape;
  std::map<std::string, int> shape_counts;  // label of each window snapshot
  Metrics metrics;
  ClassifierSeries series;  // what the classifier read (not in to_json: see --series-out)
  std::vector<TimelineEntry> timeline;  // the class of sliding windows over the analysed span

  nlohmann::json to_json() const;
};

}  // namespace amoeba::analysis
