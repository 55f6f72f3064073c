#pragma once
// The sweep's speed and ETA, from the simulated time the runs report in their progress files.
// Both stay "unknown" (nullopt) until there is something real to divide: never negative,
// never an 80000-hour first guess.
#include <map>
#include <optional>
#include <string>

namespace amoeba::sweep {

// Below these the estimate is noise: a few seconds of wall time, a fraction of a simulated
// second. Beyond kMaxEtaSeconds (about four months) the ETA is reported as unknown.
inline constexpr double kMinWallSeconds = 5, kMinSimulatedSeconds = 1e-3;
inline constexpr double kMaxEtaSeconds = 1e7;

struct Estimate {
  std::optional<double> sim_rate;  // simulated seconds per wall second
  std::optional<double> eta_s;
};
Estimate estimate(double simulated_s, double wall_s, double remaining_sim_s);

// Simulated seconds done by this orchestrator's attempts, and what the attempts in flight
// still have to do. An attempt counts from where it started (0 or its checkpoint).
class Throughput {
 public:
  void started(const std::string& point, double sim_end);
  // From the attempt's progress file: where it began and where it is.
  void observed(const std::string& point, double t_start, double t);
  // The attempt ended; a finished simulation keeps what it did (up to `reached` when the task
  // says where it stopped: early stop, extension), anything else is not counted.
  void ended(const std::string& point, bool simulation_finished,
             std::optional<double> reached = std::nullopt);

  double simulated_s() const;  // done and in flight
  double remaining_in_flight_s() const;

 private:
  struct Attempt {
    double end = 0;
    std::optional<double> t_start, t;
  };
  std::map<std::string, Attempt> in_flight_;
  double done_s_ = 0;
};

}  // namespace amoeba::sweep
