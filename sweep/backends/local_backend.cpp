#include "sweep/backends/local_backend.hpp"

#include <signal.h>

namespace amoeba::sweep {

LocalBackend::LocalBackend(int workers, std::filesystem::path engine, double task_timeout_s)
    : workers_(workers), engine_(std::move(engine)), task_timeout_s_(task_timeout_s) {}

std::string LocalBackend::describe() const {
  return "with " + std::to_string(workers_) + " worker(s)";
}

const BackendKind& local_kind() {
  static const BackendKind kind{
      .name = "local",
      .tasks_outlive_orchestrator = false,
      .handles_are_pids = true,
      // A local task dies with its orchestrator: none is running when another one starts.
      .still_running = [](const std::vector<TaskRow>&) { return std::vector<TaskRow>{}; },
      .status_line = [](const std::vector<TaskRow>&) { return std::string(); },
      .make = [](const BackendConfig& c) -> std::unique_ptr<Backend> {
        return std::make_unique<LocalBackend>(c.workers, c.engine, c.task_timeout_s);
      }};
  return kind;
}

std::size_t LocalBackend::room() const {
  const auto max = static_cast<std::size_t>(workers_);
  return pool_.size() < max ? max - pool_.size() : 0;
}

std::vector<std::string> LocalBackend::start(const std::string&,
                                             const std::vector<Launch>& launches) {
  std::vector<std::string> handles;
  for (const auto& l : launches) {
    const pid_t pid = pool_.start(Job{l.point,
                                      {engine_.string(), "task", l.run_dir.string()},
                                      l.run_dir / "task.stdout",
                                      l.run_dir / "task.log",
                                      task_timeout_s_});
    handles.push_back(std::to_string(pid));
  }
  return handles;
}

std::vector<std::string> LocalBackend::ended() {
  std::vector<std::string> points;
  for (const auto& o : pool_.poll()) points.push_back(o.key);
  return points;
}

void LocalBackend::stop(bool now) {
  pool_.signal_all(now ? SIGKILL : SIGTERM);
}

}  // namespace amoeba::sweep
