#include "analysis/run_length.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/classify.hpp"

namespace amoeba::analysis {
namespace {

bool periodic(const Look& look) {
  return (look.rd_pattern == "rotation" || look.rd_pattern == "oscillation") && look.rd_period &&
         *look.rd_period > 0;
}

// The next multiple of the check interval after t, but never past `limit`.
double next_look(double t, double interval, double limit) {
  const double k = std::floor(t / interval + kTimeSlack) + 1;
  return std::min(k * interval, limit);
}

}  // namespace

nlohmann::json to_json(const RunLengthPolicy& policy) {
  return {{"check_interval", policy.check_interval},     {"periods", policy.periods},
          {"persistence_time", policy.persistence_time}, {"min_margin", policy.min_margin},
          {"max_margin_drop", policy.max_margin_drop},   {"extend_to", policy.extend_to}};
}

bool settled(const std::vector<Look>& looks, const RunLengthPolicy& p) {
  if (looks.empty()) return false;
  const Look& now = looks.back();
  if (!now.matched || now.margin < p.min_margin) return false;
  const double tau = periodic(now) ? *now.rd_period : p.persistence_time;
  const double span = p.periods * tau;
  double best = now.margin;
  for (auto it = looks.rbegin() + 1; it != looks.rend(); ++it) {
    const Look& then = *it;
    if (!then.matched || then.motility_class != now.motility_class ||
        then.rd_pattern != now.rd_pattern || then.margin < p.min_margin)
      return false;
    best = std::max(best, then.margin);
    if (now.margin < (1 - p.max_margin_drop) * best) return false;
    if (now.t - then.t >= span - kTimeSlack) return true;
  }
  return false;
}

Verdict judge(const std::vector<Look>& looks, const RunLengthPolicy& p, double end) {
  const Look& now = looks.back();
  if (now.t < end - kTimeSlack) {
    if (settled(looks, p)) return {kEndedSettled, now.t};
    return {"", next_look(now.t, p.check_interval, end)};
  }
  if (now.matched) return {now.t > end + kTimeSlack ? kEndedExtended : kEndedAtEnd, now.t};
  const double cap = std::max(p.extend_to, end);
  if (now.t < cap - kTimeSlack) return {"", next_look(now.t, p.check_interval, cap)};
  return {cap > end + kTimeSlack ? kEndedAtCap : kEndedAtEnd, now.t};
}

namespace {

// A margin that is not a number (json_number writes NaN and infinities as null) is never
// "inside a rule".
double margin_at(const nlohmann::json& j) {
  const nlohmann::json& m = j.at("margin");
  return m.is_number() ? m.get<double>() : -1.0 / 0.0;
}

std::optional<double> period_at(const nlohmann::json& j) {
  if (j.contains("rd_period") && j["rd_period"].is_number()) return j["rd_period"].get<double>();
  return std::nullopt;
}

}  // namespace

Look look_of(const nlohmann::json& a) {
  Look look;
  look.t = a.at("window").at(1).get<double>();
  look.motility_class = a.at("motility_class").get<std::string>();
  look.matched = look.motility_class != kUndetermined;
  look.margin = margin_at(a);
  look.rd_pattern = a.at("rd_pattern").get<std::string>();
  look.rd_period = period_at(a);
  return look;
}

nlohmann::json to_json(const Look& look) {
  return {{"t", look.t},
          {"motility_class", look.motility_class},
          {"matched", look.matched},
          {"margin", std::isfinite(look.margin) ? nlohmann::json(look.margin) : nlohmann::json()},
          {"rd_pattern", look.rd_pattern},
          {"rd_period", look.rd_period ? nlohmann::json(*look.rd_period) : nlohmann::json()}};
}

Look look_from_json(const nlohmann::json& j) {
  Look look;
  look.t = j.at("t").get<double>();
  look.motility_class = j.at("motility_class").get<std::string>();
  look.matched = j.at("matched").get<bool>();
  look.margin = margin_at(j);
  look.rd_pattern = j.at("rd_pattern").get<std::string>();
  look.rd_period = period_at(j);
  return look;
}

}  // namespace amoeba::analysis
