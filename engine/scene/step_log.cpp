#include "scene/step_log.hpp"

#include <algorithm>
#include <cmath>

namespace amoeba {

void StepLog::Distribution::add(double dt) {
  const double bin = std::floor(std::log10(std::max(dt, kLowest) / kLowest) * kBinsPerDecade);
  ++bins_[static_cast<std::size_t>(std::clamp(bin, 0.0, double(kBins - 1)))];
  min_ = count_ ? std::min(min_, dt) : dt;
  max_ = count_ ? std::max(max_, dt) : dt;
  sum_ += dt;
  ++count_;
}

double StepLog::Distribution::quantile(double q) const {
  if (count_ == 0) return 0;
  const double wanted = std::clamp(q, 0.0, 1.0) * double(count_);
  std::int64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[b];
    if (bins_[b] > 0 && double(seen) >= wanted)
      return std::clamp(kLowest * std::pow(10.0, (b + 0.5) / kBinsPerDecade), min_, max_);
  }
  return max_;
}

namespace {
// A name's count; a string is made only the first time the name is met.
void count(StepLog::Counts& counts, std::string_view name) {
  const auto it = counts.find(name);
  if (it != counts.end())
    ++it->second;
  else
    counts.emplace(std::string(name), 1);
}
}  // namespace

void StepLog::record(double dt, std::string_view limiter, bool by_stability, bool truncated,
                     double stability_dt, std::string_view stability_effect) {
  dt_.add(dt);
  count(by_stability ? set_by_stability_ : limited_by_, limiter);
  if (truncated) ++truncated_;
  if (std::isfinite(stability_dt)) {
    stability_dt_.add(stability_dt);
    count(stability_by_, stability_effect);
  }
}

nlohmann::json StepLog::summary() const {
  auto counts = [](const Counts& m, const std::string& prefix) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, count] : m) out[prefix + name] = count;
    return out;
  };
  nlohmann::json limited = counts(limited_by_, "");
  limited.update(counts(set_by_stability_, "stability: "));
  return {{"steps", dt_.count()},
          {"dt_min", dt_.min()},
          {"dt_p05", dt_.quantile(0.05)},
          {"dt_median", dt_.quantile(0.5)},
          {"dt_p95", dt_.quantile(0.95)},
          {"dt_max", dt_.max()},
          {"dt_mean", dt_.mean()},
          {"truncated", truncated_},
          {"stability_dt_p05", stability_dt_.quantile(0.05)},
          {"stability_dt_median", stability_dt_.quantile(0.5)},
          {"stability_dt_p95", stability_dt_.quantile(0.95)},
          {"limited_by", limited},
          {"stability_limited_by", counts(stability_by_, "")}};
}

}  // namespace amoeba
