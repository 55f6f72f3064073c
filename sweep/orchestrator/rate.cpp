#include "sweep/orchestrator/rate.hpp"

#include <algorithm>
#include <cmath>

namespace amoeba::sweep {

Estimate estimate(double simulated_s, double wall_s, double remaining_sim_s) {
  Estimate e;
  if (!(wall_s >= kMinWallSeconds) || !(simulated_s >= kMinSimulatedSeconds)) return e;
  e.sim_rate = simulated_s / wall_s;
  const double eta = std::max(0.0, remaining_sim_s) / *e.sim_rate;
  if (std::isfinite(eta) && eta <= kMaxEtaSeconds) e.eta_s = eta;
  return e;
}

void Throughput::started(const std::string& point, double sim_end) {
  in_flight_[point] = Attempt{sim_end, {}, {}};
}

void Throughput::observed(const std::string& point, double t_start, double t) {
  const auto it = in_flight_.find(point);
  if (it == in_flight_.end()) return;
  if (!it->second.t_start) it->second.t_start = t_start;
  it->second.t = std::max(t, it->second.t.value_or(t));
}

void Throughput::ended(const std::string& point, bool simulation_finished,
                       std::optional<double> reached) {
  const auto it = in_flight_.find(point);
  if (it == in_flight_.end()) return;
  // A finished attempt simulated up to its end, even past the last progress it reported.
  if (simulation_finished && it->second.t_start)
    done_s_ += std::max(0.0, reached.value_or(it->second.end) - *it->second.t_start);
  in_flight_.erase(it);
}

double Throughput::simulated_s() const {
  double s = done_s_;
  for (const auto& [id, a] : in_flight_)
    if (a.t_start && a.t) s += std::max(0.0, *a.t - *a.t_start);
  return s;
}

double Throughput::remaining_in_flight_s() const {
  double s = 0;
  for (const auto& [id, a] : in_flight_) s += std::max(0.0, a.end - a.t.value_or(0));
  return s;
}

}  // namespace amoeba::sweep
