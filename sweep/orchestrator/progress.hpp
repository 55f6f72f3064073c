#pragma once
// The progress bar on stderr: redrawn in place on a terminal, one line per change otherwise.
#include <chrono>
#include <optional>
#include <string>

#include "input/format.hpp"  // format_duration

namespace amoeba::sweep {

struct ProgressState {
  int done = 0, running = 0, failed = 0, total = 0;
  // Simulated seconds per wall second (all workers together) and the ETA; both "unknown"
  // until sweep/orchestrator/rate.hpp has enough to go on.
  std::optional<double> sim_rate;
  std::optional<double> eta_s;
};

std::string render_progress(const ProgressState& s, int width);

class Progress {
 public:
  explicit Progress(bool enabled);
  void show(const ProgressState& s);  // rate-limited
  void finish(const ProgressState& s);

 private:
  void draw(const ProgressState& s);
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point last_ = {};
  std::string last_counts_;
};

}  // namespace amoeba::sweep
