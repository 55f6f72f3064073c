#pragma once
// Drives the points of a sweep database to completion through worker processes:
// `amoeba sweep`, `amoeba resume` and `amoeba reclassify` are three ways into the same loop.
#include <filesystem>
#include <string>

namespace amoeba::sweep {

enum class Mode {
  Sweep,       // add the sweep file's new points, then run everything not done
  Resume,      // run everything not done
  Reclassify,  // analyse again every point whose simulation finished; simulate nothing
};

struct Options {
  std::filesystem::path db;
  std::filesystem::path sweep_file;  // Mode::Sweep only
  int workers = 1;
  std::filesystem::path engine;      // the `amoeba` executable run for each job
  bool allow_engine_change = false;  // mix points of different engine builds
  bool progress = true;
  double stop_grace_s = 60;          // after SIGTERM, wait this long for checkpoints, then SIGKILL
};

// The build of this binary, as stored in every row it simulates.
std::string engine_version();

// Returns an exit code (kExit*); explains refusals and failures on stderr.
int orchestrate(Mode mode, const Options& options);

}  // namespace amoeba::sweep
