#pragma once
// One attempt of one point, as a process of its own: `amoeba task DIR...` runs each prepared
// run directory's simulation (`amoeba run`, fresh or from its checkpoint) and analysis
// (`amoeba analyze`) and leaves DIR/result.json. Every backend runs points this way: the local
// pool one task per point, Slurm one array task per chunk of points.
//
// A run directory holds: task.json (this attempt, from the orchestrator), input.json (the
// scene), log.txt (the engine's stderr, every attempt appended), the engine's own files
// (scene.json, run.h5, checkpoint.h5, progress.json), analysis.json and analysis.log, and
// result.json (schemas/task-result.md); with early stop also looks.json (every look so far).
#include <atomic>
#include <csignal>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/run_length.hpp"

namespace amoeba::sweep {

struct TaskSpec {
  std::string point;
  std::string launch;          // unique per attempt launch; result.json echoes it
  bool analysis_only = false;  // reclassify: analyse the finished run, simulate nothing
  double timeout_s = 3600;     // wall seconds per engine process
  std::filesystem::path engine;
  // Early stop and extension: the run goes in pieces to each look time (`amoeba run
  // --until`), is analysed there and judged (analysis/run_length.hpp). Absent: to time.end.
  std::optional<analysis::RunLengthPolicy> run_length;
  double end = 0;     // the scene's /time/end (needed with run_length)
  int memory_mb = 0;  // address-space limit of each engine process, MB; 0: none
};

// Readies a run directory for an attempt: a fresh one (`fresh`: a first attempt or a retry,
// whose checkpoint is not trusted) starts empty but for log.txt; a continued one keeps the
// engine's files. Any earlier result.json is removed; task.json and input.json are written.
void prepare_task(const std::filesystem::path& dir, const TaskSpec& spec,
                  const nlohmann::json& scene, bool fresh);

// Runs the tasks in order, each unless its result for this launch is there already (a Slurm
// task requeued after a node failure). Stops after the current one on SIGTERM/SIGINT.
// Returns an exit code: 0, 4 (stopped), 2 (a directory is not a prepared run directory).
int run_tasks(const std::vector<std::filesystem::path>& dirs);

// The run directories listed in `manifest` (one a line) for array task `index` of `chunk`.
std::vector<std::filesystem::path> chunk_of(const std::filesystem::path& manifest, long index,
                                            long chunk);

}  // namespace amoeba::sweep
