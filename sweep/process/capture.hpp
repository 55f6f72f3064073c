#pragma once
// Runs a command (searched in PATH) to completion and returns what it printed: for the Slurm
// client commands (sbatch, squeue, sacct), whose answers are read from their stdout.
#include <string>
#include <vector>

namespace amoeba::sweep {

struct Captured {
  bool started = false;  // false: not found or not executable
  int code = -1;         // exit code; -1 if killed by a signal
  std::string out, err;
};

Captured capture(const std::vector<std::string>& argv);

}  // namespace amoeba::sweep
