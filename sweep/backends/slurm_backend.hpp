#pragma once
// The Slurm backend: the points of one launch become one job array (sbatch), each array task
// running `amoeba task` on a chunk of them; squeue says which tasks are still alive. Run
// directories, the manifest and the engine binary must be on a filesystem the nodes share.
#include <chrono>
#include <map>
#include <optional>
#include <utility>

#include "sweep/backends/backend.hpp"

namespace amoeba::sweep {

// Slurm's state of each (launch, slot) array task it still knows, e.g. RUNNING, PENDING,
// COMPLETED, CANCELLED; nullopt when squeue could not be asked.
using SlurmStates = std::map<std::pair<std::string, int>, std::string>;
std::optional<SlurmStates> slurm_states(const std::set<std::string>& launches);
bool slurm_state_is_final(const std::string& state);

class SlurmBackend final : public Backend {
 public:
  SlurmBackend(SlurmOptions options, std::filesystem::path engine, std::filesystem::path runs_dir);
  const BackendKind& kind() const override { return slurm_kind(); }
  std::string describe() const override { return "as Slurm job arrays"; }
  std::size_t room() const override { return static_cast<std::size_t>(-1); }
  int slot(std::size_t position) const override;
  std::vector<std::string> start(const std::string& launch,
                                 const std::vector<Launch>& launches) override;
  void adopt(const std::vector<TaskRow>& live) override;
  std::vector<std::string> ended() override;
  std::size_t in_flight() const override;
  void stop(bool) override {}
  double result_grace_s() const override { return 10; }
  double result_scan_s() const override { return 2; }

 private:
  SlurmOptions opt_;
  std::filesystem::path engine_, runs_dir_;
  // (launch, slot) -> the points of that array task.
  std::map<std::pair<std::string, int>, std::vector<std::string>> tasks_;
  std::chrono::steady_clock::time_point last_query_{};
};

}  // namespace amoeba::sweep
