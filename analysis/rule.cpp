#include "analysis/rule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace amoeba::analysis {

double Condition::margin() const {
  const double scale = threshold != 0 ? std::abs(threshold) : 1.0;
  const double m = (at_least ? value - threshold : threshold - value) / scale;
  if (std::isnan(m)) return -10;
  return std::clamp(m, -10.0, 10.0);
}

double Rule::margin() const {
  double m = std::numeric_limits<double>::infinity();
  for (const Condition& c : conditions) m = std::min(m, c.margin());
  return conditions.empty() ? 0.0 : m;
}

Decision decide(const std::vector<Rule>& rules) {
  Decision d;
  double rejected = std::numeric_limits<double>::infinity();  // min over earlier -margin
  double best = -std::numeric_limits<double>::infinity();
  for (const Rule& r : rules) {
    const double m = r.margin();
    if (m >= 0) {
      d.label = r.label;
      d.matched = true;
      d.margin = std::min(m, rejected);
      return d;
    }
    rejected = std::min(rejected, -m);
    if (m > best) {
      best = m;
      d.label = r.label;
      d.margin = m;
    }
  }
  return d;
}

nlohmann::json json_number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

nlohmann::json to_json(const std::vector<Rule>& rules) {
  nlohmann::json out = nlohmann::json::array();
  for (const Rule& r : rules) {
    nlohmann::json conditions = nlohmann::json::array();
    for (const Condition& c : r.conditions)
      conditions.push_back({{"feature", c.feature},
                            {"value", json_number(c.value)},
                            {"op", c.at_least ? ">=" : "<="},
                            {"threshold", c.threshold},
                            {"margin", c.margin()}});
    out.push_back({{"label", r.label},
                   {"holds", r.holds()},
                   {"margin", r.margin()},
                   {"conditions", conditions}});
  }
  return out;
}

}  // namespace amoeba::analysis
