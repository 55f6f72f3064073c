#pragma once
// Reads the engine's DIR/progress.json (schemas/progress-file.md): how far a run is and how it
// ended. The sweep learns both from this file and the exit code, never from stderr prose.
#include <filesystem>
#include <optional>
#include <string>

namespace amoeba::sweep {

struct RunProgress {
  std::string state;  // running | finished | unstable | interrupted
  double t = 0, t_start = 0, end = 0;
  std::string reason;  // the named instability when unstable
  std::string cause;   // when unstable: "numerical" or "model" (ill-posed); "" from older builds
};

// Nullopt when the file is absent or not a whole progress object of this format.
std::optional<RunProgress> read_run_progress(const std::filesystem::path& run_dir);
std::optional<RunProgress> parse_run_progress(const std::string& text);

}  // namespace amoeba::sweep
