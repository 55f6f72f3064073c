#pragma once
// Drives the points of a sweep database to completion through a backend (the local pool or
// Slurm): `amoeba sweep`, `resume`, `reclassify` and `collect` are ways into the same loop.
#include <filesystem>
#include <string>

#include "sweep/backends/backend.hpp"

namespace amoeba::sweep {

enum class Mode {
  Sweep,       // add the sweep file's new points, then run everything not done
  Resume,      // run everything not done
  Reclassify,  // analyse again every point whose simulation finished; simulate nothing
  Collect,     // gather the results of tasks that ended; start nothing
};

struct Options {
  std::filesystem::path db;
  std::filesystem::path sweep_file;  // Mode::Sweep only
  int workers = 1;                   // local backend
  std::string backend = "local";     // a BackendKind's name (sweep/backends/backend.hpp)
  SlurmOptions slurm;
  bool wait = true;                  // Slurm: watch the tasks until they end (else submit, exit)
  std::filesystem::path engine;      // the `amoeba` executable each task runs
  bool allow_engine_change = false;  // mix points of different engine builds
  bool progress = true;
  double stop_grace_s = 60;  // after SIGTERM, wait this long for checkpoints, then SIGKILL
  int refine_levels = 0;     // sweep, resume: halvings of the kC x k_sigma grid at borders
};

// The build of this binary, as stored in every row it simulates.
std::string engine_version();

// Returns an exit code (kExit*); explains refusals and failures on stderr.
int orchestrate(Mode mode, const Options& options);

}  // namespace amoeba::sweep
