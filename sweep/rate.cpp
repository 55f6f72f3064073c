#include "sweep/rate.hpp"

#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <vector>

namespace amoeba::sweep {
namespace {

std::optional<double> progress_time(const std::string& line) {
  if (line.rfind("t = ", 0) != 0) return std::nullopt;
  const char* begin = line.c_str() + 4;
  char* end = nullptr;
  const double t = std::strtod(begin, &end);
  if (end == begin || std::string(end).rfind(" / ", 0) != 0) return std::nullopt;
  if (!std::isfinite(t) || t < 0) return std::nullopt;
  return t;
}

}  // namespace

std::optional<double> last_progress_time(const std::string& text, bool starts_at_line) {
  std::vector<std::string> lines;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t nl = std::min(text.find('\n', at), text.size());
    lines.push_back(text.substr(at, nl - at));
    at = nl + 1;
  }
  const std::size_t skip = starts_at_line ? 0 : 1;
  for (std::size_t i = lines.size(); i > skip; --i)
    if (auto t = progress_time(lines[i - 1])) return t;
  return std::nullopt;
}

Estimate estimate(double simulated_s, double wall_s, double remaining_sim_s) {
  Estimate e;
  if (!(wall_s >= kMinWallSeconds) || !(simulated_s >= kMinSimulatedSeconds)) return e;
  e.sim_rate = simulated_s / wall_s;
  const double eta = std::max(0.0, remaining_sim_s) / *e.sim_rate;
  if (std::isfinite(eta) && eta <= kMaxEtaSeconds) e.eta_s = eta;
  return e;
}

}  // namespace amoeba::sweep
