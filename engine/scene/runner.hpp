#pragma once
// Drives one run end to end: output cadence (series, snapshots, checkpoints), progress on
// stderr and in DIR/progress.json, resume from a checkpoint, clean stop on SIGINT/SIGTERM,
// and exit codes.
#include <optional>
#include <string>

namespace amoeba {

struct RunOptions {
  std::string scene_path;  // new run: the scene file
  std::string dir;         // output directory
  bool resume = false;     // continue DIR from its checkpoint (or start DIR/scene.json afresh)
  bool quiet = false;
  // Stop at this simulated time instead of the scene's time.end: earlier (the run is
  // "paused", resumable) or later (an extension past the scene's end). A checkpoint is written
  // at the end of every run, so a later --resume --until continues it bit for bit.
  std::optional<double> until;
};

// Returns the process exit code (command.hpp: ok, bad input, unstable, interrupted).
int run_scene(const RunOptions& options);

}  // namespace amoeba
