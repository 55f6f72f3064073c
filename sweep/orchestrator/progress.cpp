#include "sweep/orchestrator/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace amoeba::sweep {

std::string render_progress(const ProgressState& s, int width) {
  const int finished = s.done + s.failed;
  const int filled = s.total ? width * finished / s.total : width;
  std::string bar = "[" + std::string(filled, '#') + std::string(width - filled, '.') + "]";
  char rate[32] = "unknown";
  if (s.sim_rate) std::snprintf(rate, sizeof rate, "%.3g", *s.sim_rate);
  char buf[200];
  std::snprintf(buf, sizeof buf, " %d/%d done, %d running, %d failed | %s sim s/s | ETA %s", s.done,
                s.total, s.running, s.failed, rate,
                s.eta_s ? format_duration(*s.eta_s).c_str() : "unknown");
  return bar + buf;
}

Progress::Progress(bool enabled) : enabled_(enabled), tty_(isatty(STDERR_FILENO) == 1) {}

void Progress::show(const ProgressState& s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const std::string counts =
      std::to_string(s.done) + "/" + std::to_string(s.running) + "/" + std::to_string(s.failed);
  // A log file gets a line when a count changes (or every 30 s); a terminal twice a second.
  const auto period = tty_ ? std::chrono::milliseconds(500) : std::chrono::milliseconds(30000);
  if (counts == last_counts_ && now - last_ < period) return;
  last_counts_ = counts;
  last_ = now;
  draw(s);
}

void Progress::finish(const ProgressState& s) {
  if (!enabled_) return;
  // A log file already has the line if nothing changed since; a terminal ends the bar.
  if (!tty_) return show(s);
  draw(s);
  std::fputc('\n', stderr);
}

void Progress::draw(const ProgressState& s) {
  std::fprintf(stderr, tty_ ? "\r%s\x1b[K" : "%s\n", render_progress(s, 30).c_str());
  std::fflush(stderr);
}

}  // namespace amoeba::sweep
