#pragma once
// How long a run of a sweep runs: early stop once its class is settled, extension while it is
// undetermined. A run is looked at every `check_interval` seconds of simulated time (the class
// over its last `window` seconds, as the final analysis would give it at that time); after
// each look, judge() says stop (and why) or where to look next.
//
// Settled: the same class (by a matching rule, not `undetermined`), with the same RD pattern,
// at every look over the last `periods` characteristic times, each with margin >= min_margin,
// and the margin now not below (1 - max_margin_drop) times its best in that span. The
// characteristic time is the RD period when the cortex pattern is periodic (rotation,
// oscillation), else `persistence_time`: a straight run's own persistence time cannot be
// measured before it turns, so a static patch is trusted only for this long.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace amoeba::analysis {

struct RunLengthPolicy {
  double check_interval = 100;    // s; a multiple of the scene's snapshot interval
  double periods = 2;             // characteristic times the class must have held
  double persistence_time = 300;  // s: the characteristic time of a static patch
  double min_margin = 0.05;       // every look in the span at least this far inside its rule
  // A margin fallen by more than this fraction of its best is a class leaving its rule (a
  // runner that began to turn, a stationary cell whose trajectory nears its edge).
  double max_margin_drop = 0.2;
  // s: an `undetermined` run at time.end continues until a look finds a class, at most to
  // this time; 0 (or <= time.end): never extended.
  double extend_to = 0;
};

// The policy as the sweep file writes it (sweep/plan/sweep_options.cpp declares its keys).
nlohmann::json to_json(const RunLengthPolicy& policy);

// What one look at a run found (from the `amoeba analyze` output at that time).
struct Look {
  double t = 0;                // s: simulated time of the look
  std::string motility_class;  // the class, or "undetermined"
  bool matched = false;        // a rule held
  double margin = 0;
  std::string rd_pattern;           // rotation | oscillation | polarisation | none
  std::optional<double> rd_period;  // s, for rotation and oscillation
};

// How a run ended: ran to time.end; stopped early, settled; ran past time.end until its class
// was determined; or reached the cap still undetermined.
inline constexpr const char* kEndedAtEnd = "end";
inline constexpr const char* kEndedSettled = "settled";
inline constexpr const char* kEndedExtended = "extended";
inline constexpr const char* kEndedAtCap = "cap";

// Simulated times are sums of steps: equal within this.
inline constexpr double kTimeSlack = 1e-6;

struct Verdict {
  std::string ended_by;  // empty: go on to `next`
  double next = 0;       // s: where to look next
};

// `looks` in time order, the last one now; `end` the scene's time.end.
Verdict judge(const std::vector<Look>& looks, const RunLengthPolicy& policy, double end);
// Whether the last look finds the class settled (the rule above).
bool settled(const std::vector<Look>& looks, const RunLengthPolicy& policy);

// The look an `amoeba analyze` output makes, at the end of its window. Throws
// nlohmann::json::exception if a key is missing.
Look look_of(const nlohmann::json& analysis);
nlohmann::json to_json(const Look& look);
Look look_from_json(const nlohmann::json& j);

}  // namespace amoeba::analysis
