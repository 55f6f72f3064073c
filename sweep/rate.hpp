#pragma once
// The sweep's speed and ETA, from what the workers' logs say. Both stay "unknown" (nullopt)
// until there is something real to divide: never negative, never an 80000-hour first guess.
#include <optional>
#include <string>

namespace amoeba::sweep {

// Below these the estimate is noise: a few seconds of wall time, a fraction of a simulated
// second. Beyond kMaxEtaSeconds (about four months) the ETA is reported as unknown.
inline constexpr double kMinWallSeconds = 5, kMinSimulatedSeconds = 1e-3;
inline constexpr double kMaxEtaSeconds = 1e7;

// The simulated time of the last whole engine progress line ("t = 12.5 / 200 s  dt = ...") in
// `text`; `starts_at_line` says whether text begins at a line start (else its first line is
// cut and ignored). Other lines, and the "dt = " inside a progress line, are not read as t.
std::optional<double> last_progress_time(const std::string& text, bool starts_at_line);

struct Estimate {
  std::optional<double> sim_rate;  // simulated seconds per wall second
  std::optional<double> eta_s;
};
Estimate estimate(double simulated_s, double wall_s, double remaining_sim_s);

}  // namespace amoeba::sweep
