#include "analysis/result.hpp"

#include <cmath>
#include <numbers>

#include "analysis/thresholds.hpp"

namespace amoeba::analysis {
namespace {

nlohmann::json optional_number(const std::optional<double>& x) {
  return x ? json_number(*x) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json AnalysisResult::to_json() const {
  const MotilityFeatures& m = motility;
  const PatternFeatures& p = rd.features;
  const double circle_period =
      m.turning.mean_rate != 0 ? 2 * std::numbers::pi / std::abs(m.turning.mean_rate) : NAN;
  nlohmann::json features = {
      {"time_inside_min", json_number(m.time_inside_min)},
      {"min_phi_on_trajectory", json_number(m.min_phi_on_trajectory)},
      {"straightness", json_number(m.path.straightness)},
      {"velocity_turns", json_number(m.turning.turns)},
      {"turning_rate_signed", json_number(m.turning.mean_rate)},
      {"turning_rate_cv", json_number(m.turning.rate_cv)},
      {"circle_period", json_number(circle_period)},
      {"vacf_min", json_number(m.vacf.minimum)},
      {"vacf_lag_step", json_number(m.vacf.lag_step)},
      {"vacf", m.vacf.values},
      {"patch_mean_polarity", json_number(p.mean_magnitude)},
      {"patch_polarity_cv", json_number(p.magnitude_cv)},
      {"patch_turns", json_number(p.turns)},
      {"patch_steadiness", json_number(p.steadiness)},
      {"patch_static_fraction", json_number(p.static_fraction)},
      {"reversals", p.reversals},
      {"reversal_interval_cv", json_number(p.reversal_interval_cv)},
      {"reversal_dip_ratio", json_number(p.dip_ratio)},
      {"rd_margin", json_number(rd.margin)},
      {"rd_rules", analysis::to_json(rd.rules)},
      {"rules", analysis::to_json(classification.rules)},
      {"rule_matched", classification.matched},
      {"shape_counts", shape_counts},
  };
  nlohmann::json line = nlohmann::json::array();
  for (const auto& w : timeline)
    line.push_back({{"t0", w.t0},
                    {"t1", w.t1},
                    {"motility_class", w.motility_class},
                    {"nearest_class", w.nearest_class},
                    {"margin", json_number(w.margin)},
                    {"rd_pattern", w.rd_pattern}});
  return {
      {"classifier_version", kClassifierVersion},
      {"status", status},
      {"stop_reason", stop_reason},
      {"dropped_snapshots", dropped_snapshots},
      {"motility_class", classification.motility_class},
      {"nearest_class", classification.nearest_class},
      {"margin", json_number(classification.margin)},
      {"shape", shape},
      {"rd_pattern", rd.kind},
      {"rd_period", optional_number(rd.period)},
      {"window", {t0, t1}},
      {"samples", samples},
      {"metrics",
       {{"mean_speed", json_number(metrics.mean_speed)},
        {"net_displacement", json_number(metrics.net_displacement)},
        {"path_length", json_number(metrics.path_length)},
        {"straightness", json_number(metrics.straightness)},
        {"mean_elongation", json_number(metrics.mean_elongation)},
        {"mean_polarity", json_number(metrics.mean_polarity)},
        {"turning_rate", json_number(metrics.turning_rate)},
        {"vacf_first_zero", optional_number(metrics.vacf_first_zero)},
        {"cortical_flow", optional_number(metrics.cortical_flow)},
        {"cytosolic_flow", optional_number(metrics.cytosolic_flow)}}},
      {"features", features},
      {"timeline", line},
  };
}

}  // namespace amoeba::analysis
