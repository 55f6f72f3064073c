#include "analysis/classify.hpp"

namespace amoeba::analysis {

std::vector<Rule> motility_rules(const MotilityFeatures& f, const Thresholds& th) {
  return {
      {"stationary",
       {th.stationary_literal
            ? Condition{"min_phi_on_trajectory", f.min_phi_on_trajectory, th.stationary_phi, true}
            : Condition{"time_inside_min", f.time_inside_min, th.stationary_min_time_inside,
                        true}}},
      {"circular_runner",
       {{"velocity_turns", f.turning.turns, th.circular_min_turns, true},
        {"turning_rate_cv", f.turning.rate_cv, th.circular_max_turning_cv, false},
        {"vacf_min", f.vacf.minimum, th.circular_max_vacf_min, false}}},
      {"persistent_runner",
       {{"straightness", f.path.straightness, th.persistent_min_straightness, true},
        {"vacf_min", f.vacf.minimum, th.persistent_min_vacf, true}}},
      {"alternating_runner", oscillation_conditions(f.pattern, th)},
      {"run_and_turn",
       {{"patch_static_fraction", f.pattern.static_fraction, th.run_and_turn_min_static, true}}},
  };
}

const std::vector<std::string>& motility_classes() {
  static const std::vector<std::string> classes = [] {
    std::vector<std::string> out;
    for (const Rule& r : motility_rules(MotilityFeatures{}, Thresholds{})) out.push_back(r.label);
    return out;
  }();
  return classes;
}

Classification classify(const MotilityFeatures& f, const Thresholds& th) {
  Classification c;
  c.rules = motility_rules(f, th);
  const Decision d = decide(c.rules);
  c.nearest_class = d.label;
  c.motility_class = d.matched ? d.label : kUndetermined;
  c.margin = d.margin;
  c.matched = d.matched;
  return c;
}

}  // namespace amoeba::analysis
