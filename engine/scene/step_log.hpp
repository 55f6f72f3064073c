#pragma once
// What set each step's dt, what the stability limits alone would have allowed (the headroom
// behind an error-limited step), and how both were distributed, over the steps of one process
// (a resumed run counts from its resume, like the per-effect timers). Every speed-up of the time
// loop is a change in one of these numbers, so `amoeba run` prints them and writes them to the
// run file.
// dt is binned logarithmically (25 bins a decade): quantiles within half a bin (5 % of dt), the
// extremes and the mean exact, in constant memory whatever the run's length.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace amoeba {

class StepLog {
 public:
  // Steps by name, found without making a string (heterogeneous lookup).
  using Counts = std::map<std::string, long, std::less<>>;
  // A log-binned distribution of step sizes.
  class Distribution {
   public:
    void add(double dt);
    // The dt below which a fraction q of the samples lie (geometric centre of its bin, within
    // the exact extremes; 0 if empty).
    double quantile(double q) const;
    double min() const { return min_; }
    double max() const { return max_; }
    double mean() const { return count_ ? sum_ / double(count_) : 0.0; }
    long count() const { return count_; }

   private:
    static constexpr int kBinsPerDecade = 25;
    static constexpr double kLowest = 1e-9;            // s; smaller steps share the first bin
    static constexpr int kBins = 12 * kBinsPerDecade;  // up to 1e3 s
    std::array<std::int64_t, kBins> bins_{};
    long count_ = 0;
    double min_ = 0, max_ = 0, sum_ = 0;
  };

  // One step of length dt whose size the policy chose for `limiter`: the error estimate,
  // time.dt_max, time.dt, or (`by_stability`) the effect whose stability limit bound it;
  // `truncated` when it was cut short to land on an output time. `stability_dt` is safety x
  // the smallest stability limit at the step, imposed by `stability_effect` (infinite and empty
  // when none). Called every step: no string is built here.
  void record(double dt, std::string_view limiter, bool by_stability, bool truncated,
              double stability_dt, std::string_view stability_effect);

  long steps() const { return dt_.count(); }
  const Distribution& dt() const { return dt_; }
  // {"steps", "dt_min", "dt_p05", "dt_median", "dt_p95", "dt_max", "dt_mean", "truncated",
  //  "stability_dt_p05", "stability_dt_median", "stability_dt_p95",
  //  "limited_by": {limiter: steps; "stability: EFFECT" for a stability limit},
  //  "stability_limited_by": {effect: steps}}
  nlohmann::json summary() const;

 private:
  Distribution dt_, stability_dt_;
  // Steps the policy set (error estimate, ...), steps a stability limit set (by effect), and
  // steps per smallest stability limit whatever set dt (by effect).
  Counts limited_by_, set_by_stability_, stability_by_;
  long truncated_ = 0;
};

}  // namespace amoeba
