#include "sweep/backends/local_backend.hpp"

#include <signal.h>

namespace amoeba::sweep {

LocalBackend::LocalBackend(int workers, std::filesystem::path engine, double task_timeout_s)
    : workers_(workers), engine_(std::move(engine)), task_timeout_s_(task_timeout_s) {}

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

void LocalBackend::stop(bool now) { pool_.signal_all(now ? SIGKILL : SIGTERM); }

}  // namespace amoeba::sweep
