#include "scene/progress_file.hpp"

#include <nlohmann/json.hpp>

#include "input/atomic_file.hpp"

namespace amoeba {

ProgressFile::ProgressFile(std::filesystem::path dir, double t_start, double end)
    : file_(std::move(dir) / "progress.json"), t_start_(t_start), end_(end) {}

void ProgressFile::running(double t, long step, double dt) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::seconds(1)) return;
  last_ = now;
  // Not synced: a lost update after a machine crash only makes the sweep's ETA older.
  write("running", t, step, dt, "", "", false);
}

void ProgressFile::outcome(const std::string& state, double t, long step, double dt,
                           const std::string& reason, const std::string& cause) {
  write(state, t, step, dt, reason, cause, true);
}

void ProgressFile::write(const std::string& state, double t, long step, double dt,
                         const std::string& reason, const std::string& cause, bool durable) {
  const nlohmann::json doc = {{"format", "amoeba-progress/1"},
                              {"state", state},
                              {"t", t},
                              {"t_start", t_start_},
                              {"end", end_},
                              {"step", step},
                              {"dt", dt},
                              {"reason", reason},
                              {"cause", cause}};
  write_atomically(file_, doc.dump() + "\n", durable);
}

}  // namespace amoeba
