#pragma once
// Runs the accuracy study's cases as `amoeba run` worker processes, `jobs` at a time, and keeps
// each finished case as RUNS/ID/result.json (written whole: tmp + rename), so an interrupted
// study continues where it stopped and a finished one is re-reported without re-running.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/study/accuracy_cases.hpp"

namespace amoeba::sweep::accuracy {

struct RunOptions {
  std::filesystem::path runs_dir;
  std::filesystem::path engine;  // the `amoeba` executable
  int jobs = 1;
  double timeout_s = 4 * 3600;  // wall seconds per case
  bool keep_runs = false;       // keep run.h5 of finished cases (large)
};

// result.json of a case: {"status": finished|unstable|crashed|timeout|bad_scene,
//   "exit_code", "reason", "cpu_s", "wall_s", "sim_end" (reached), "mass_drift" (largest
//   relative change of s+a+c and in+c), "steps", "analysis": {"UNTIL": analyze output or
//   {"error": ...}}}.
// Returns the results of every case (the ones run now and the ones found), by case id.
// Stops early, keeping what finished, when SIGINT or SIGTERM arrives.
std::map<std::string, nlohmann::json> run_cases(const std::vector<Case>& cases,
                                                const RunOptions& options);

// The results already kept in `runs_dir` for these cases (none run).
std::map<std::string, nlohmann::json> load_results(const std::vector<Case>& cases,
                                                   const std::filesystem::path& runs_dir);

// The analysis key of an end time in result.json ("1000").
std::string until_key(double until);

}  // namespace amoeba::sweep::accuracy
