#pragma once
// Where the tasks of a sweep run (sweep/task/task.hpp): the orchestrator's loop hands prepared run
// directories to a backend and learns from it when their tasks have ended; what a task did it
// reads from the task's result file, the same for every backend.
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

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;  // as in tasks.backend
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
  virtual bool tasks_outlive_orchestrator() const = 0;
  // Seconds a result file may lag its task's end (a shared filesystem shows it late); and how
  // often to look for results of tasks still running (Slurm chunks write them one by one).
  virtual double result_grace_s() const = 0;
  virtual double result_scan_s() const = 0;
};

}  // namespace amoeba::sweep
