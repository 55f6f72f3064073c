#pragma once
// Drives one run end to end: output cadence (series, snapshots, checkpoints), progress on
// stderr and in DIR/progress.json, resume from a checkpoint, clean stop on SIGINT/SIGTERM,
// and exit codes.
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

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

class Simulation;

// The simulation of a loaded scene; an initial state that is already unstable is bad input
// (InputError), like an invalid effect option.
std::unique_ptr<Simulation> build_simulation(const Scene& scene);

// Everything `amoeba run` checks of a scene before it writes anything (keys, types, bounds,
// the effects' options and couplings, the initial state), in-process: a sweep refuses a point
// the engine would refuse. Throws InputError naming the key and the rule; `base_dir` resolves
// relative file paths.
Scene validate_scene(const nlohmann::json& scene, const std::string& base_dir);

// Returns the process exit code (command.hpp: ok, bad input, unstable, interrupted).
int run_scene(const RunOptions& options);

}  // namespace amoeba
