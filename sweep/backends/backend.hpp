#pragma once
// Where the tasks of a sweep run (sweep/task/task.hpp): the orchestrator's loop hands prepared run
// directories to a backend and learns from it when their tasks have ended; what a task did it
// reads from the task's result file, the same for every backend.
//
// A database can hold the task rows of every kind of backend (a sweep started on Slurm and
// resumed locally), so what recovery, `status` and `collect` must know about a task row comes
// from its kind (BackendKind, looked up by the row's `backend`), not from the backend that
// happens to run now.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "sweep/store/store.hpp"

namespace amoeba::sweep {

struct Launch {
  std::string point;
  std::filesystem::path run_dir;
};

struct SlurmOptions {
  std::string partition;  // "" = the cluster's default
  std::string time;       // per array task, sbatch --time syntax; "" = the partition's default
  int array_max = 0;      // array tasks running at once (sbatch --array=...%M); 0 = no limit
  int chunk = 1;          // points per array task
};

// What every kind's factory may read; each takes its own part.
struct BackendConfig {
  int workers = 1;                 // local: tasks at once
  std::filesystem::path engine;    // the `amoeba` executable each task runs
  std::filesystem::path runs_dir;  // the sweep's run directories
  double task_timeout_s = 0;       // local: a safety net above the task's own timeouts
  SlurmOptions slurm;
};

struct BackendKind;

class Backend {
 public:
  virtual ~Backend() = default;
  virtual const BackendKind& kind() const = 0;
  // How it runs tasks, for the start line ("with 2 worker(s)", "as Slurm job arrays").
  virtual std::string describe() const = 0;
  // How many more tasks it takes now.
  virtual std::size_t room() const = 0;
  // Array slot of the position-th task of one launch (Slurm chunks points; local: 0).
  virtual int slot(std::size_t position) const = 0;
  // Starts the tasks of one launch (run directories prepared, rows written); returns each
  // point's handle (local: pid; Slurm: JOBID_INDEX). Throws std::runtime_error on refusal.
  virtual std::vector<std::string> start(const std::string& launch,
                                         const std::vector<Launch>& launches) = 0;
  // Tasks of an earlier orchestrator that still run, to watch as if started here.
  virtual void adopt(const std::vector<TaskRow>& live) = 0;
  // Points whose task ended since the last call.
  virtual std::vector<std::string> ended() = 0;
  virtual std::size_t in_flight() const = 0;
  // Stop requested: `now` after a second request or the grace period. A backend whose tasks
  // outlive the orchestrator (Slurm) leaves them running.
  virtual void stop(bool now) = 0;
  // Seconds a result file may lag its task's end (a shared filesystem shows it late); and how
  // often to look for results of tasks still running (Slurm chunks write them one by one).
  virtual double result_grace_s() const = 0;
  virtual double result_scan_s() const = 0;
};

// One kind of backend: its name (tasks.backend, --backend), what its task rows mean, and its
// factory. Each is defined in its backend's file; backend_kinds() lists them.
struct BackendKind {
  std::string name;
  // Its tasks keep running when the orchestrator ends (Slurm). Those of a kind that does not
  // (local) are orphans once their orchestrator is gone: killed before their points start again.
  bool tasks_outlive_orchestrator = false;
  bool handles_are_pids = false;  // a task's handle is its worker's pid (points.worker_pid)
  // Of these task rows, all of this kind, those still queued or running. Throws
  // std::runtime_error when that cannot be known now.
  std::vector<TaskRow> (*still_running)(const std::vector<TaskRow>& tasks) = nullptr;
  // A line for `amoeba status` about these task rows (with its newline), or "".
  std::string (*status_line)(const std::vector<TaskRow>& tasks) = nullptr;
  std::unique_ptr<Backend> (*make)(const BackendConfig& config) = nullptr;
};

const BackendKind& local_kind();
const BackendKind& slurm_kind();
// Every kind this build knows, the default first.
const std::vector<const BackendKind*>& backend_kinds();
// The kind of that name; a name this build does not know (a row of a newer build) throws
// std::runtime_error naming it.
const BackendKind& backend_kind(const std::string& name);

}  // namespace amoeba::sweep
