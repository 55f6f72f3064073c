#pragma once
// DIR/progress.json: the run's progress and outcome for programs (format in
// schemas/progress-file.md). The sweep reads it instead of the human progress lines on stderr.
#include <chrono>
#include <filesystem>
#include <string>

namespace amoeba {

class ProgressFile {
 public:
  // `t_start`: where this attempt began (0, or a checkpoint's time).
  ProgressFile(std::filesystem::path dir, double t_start, double end);

  // Rewrites the file at most once a second while running.
  void running(double t, long step, double dt);
  // The outcome: "finished", "unstable" (reason: the named instability; cause: "numerical" or
  // "model") or "interrupted".
  void outcome(const std::string& state, double t, long step, double dt, const std::string& reason,
               const std::string& cause = "");

 private:
  void write(const std::string& state, double t, long step, double dt, const std::string& reason,
             const std::string& cause, bool durable);
  std::filesystem::path file_;
  double t_start_, end_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace amoeba
