#pragma once
// Threshold rules with normalised margins, shared by the RD-pattern detector, the motility
// classifier and the shape labels, so every decision reports how close it was.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace amoeba::analysis {

struct Condition {
  std::string feature;
  double value = 0;
  double threshold = 0;
  bool at_least = true;  // holds when value >= threshold (else when value <= threshold)

  // (value - threshold) / |threshold| (scale 1 for a zero threshold), signed so that >= 0
  // means the condition holds; clamped to [-10, 10] so a far-off value stays readable.
  double margin() const;
};

struct Rule {
  std::string label;
  std::vector<Condition> conditions;

  double margin() const;  // the weakest condition: >= 0 iff every condition holds
  bool holds() const { return margin() >= 0; }
};

struct Decision {
  std::string label;
  bool matched = false;  // false: no rule held; label is the rule closest to holding
  double margin = 0;
};

// The first rule that holds wins. Its margin is the smaller of its own margin and the margins
// by which every earlier rule failed, i.e. the distance to the nearest change of label.
// When none holds, the label of the rule with the largest (negative) margin is returned.
Decision decide(const std::vector<Rule>& rules);

// JSON helpers: non-finite numbers become null.
nlohmann::json json_number(double x);
nlohmann::json to_json(const std::vector<Rule>& rules);

}  // namespace amoeba::analysis
