#pragma once
// The default backend: one `amoeba task` process per point, at most `workers` at once, on this
// machine (sweep/process/pool.hpp isolates each in its own process group).
#include "sweep/backends/backend.hpp"
#include "sweep/process/pool.hpp"

namespace amoeba::sweep {

class LocalBackend final : public Backend {
 public:
  // `task_timeout_s`: a safety net above the task's own per-process timeouts.
  LocalBackend(int workers, std::filesystem::path engine, double task_timeout_s);
  const BackendKind& kind() const override { return local_kind(); }
  std::string describe() const override;
  std::size_t room() const override;
  int slot(std::size_t) const override { return 0; }
  std::vector<std::string> start(const std::string& launch,
                                 const std::vector<Launch>& launches) override;
  // A local task never outlives its orchestrator: nothing to adopt.
  void adopt(const std::vector<TaskRow>&) override {}
  std::vector<std::string> ended() override;
  std::size_t in_flight() const override { return pool_.size(); }
  void stop(bool now) override;
  double result_grace_s() const override { return 0; }
  double result_scan_s() const override { return 0; }

 private:
  int workers_;
  std::filesystem::path engine_;
  double task_timeout_s_;
  Pool pool_;
};

}  // namespace amoeba::sweep
