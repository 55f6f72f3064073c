#pragma once
// What one task attempt of a point did: DIR/result.json, written by `amoeba task` (atomically,
// synced) and gathered into the database by the orchestrator. Only facts (exit codes, the
// engine's progress file, the analysis output); what they mean for the point is policy.hpp's.
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "sweep/process/pool.hpp"

namespace amoeba::sweep {

inline constexpr const char* kResultFormat = "amoeba-task-result/1";

struct TaskResult {
  std::string point, launch;  // echo of the task's task.json: which attempt this is
  ProcessEnd simulation;      // not run: the simulation had finished already
  std::string sim_state;      // progress.json state after it ("" if none)
  std::string sim_reason;     // progress.json reason (unstable)
  std::string sim_cause;      // progress.json cause (unstable): numerical | model
  std::string sim_message;    // the engine's message: first stderr line (exit 2), last (exit 7)
  ProcessEnd analysis;
  nlohmann::json analysis_output;  // `amoeba analyze` stdout if it is a JSON object, else null
  std::string analysis_message;    // last line of its stderr
  std::string log_tail;            // tail of the attempt's stderr
  bool stop_requested = false;     // the task got SIGTERM/SIGINT (a stop, not a failure)
  // How the run ended (analysis/run_length.hpp: end | settled | extended | cap) once its
  // simulation is done and analysed; empty otherwise (and for an analysis-only task).
  std::string ended_by;
  double t_reached = 0;                            // s: simulated time the run reached
  nlohmann::json looks = nlohmann::json::array();  // with early stop: every look, in order
  bool in_pieces = false;                          // run with early stop (pieces and looks)
};

nlohmann::json to_json(const TaskResult& r);
// Nullopt if the text is not a whole result of this format.
std::optional<TaskResult> parse_task_result(const std::string& text);

std::filesystem::path result_path(const std::filesystem::path& run_dir);
std::optional<TaskResult> read_task_result(const std::filesystem::path& run_dir);
void write_task_result(const std::filesystem::path& run_dir, const TaskResult& r);

}  // namespace amoeba::sweep
