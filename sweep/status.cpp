#include "sweep/status.hpp"

#include <ostream>

#include "sweep/pool.hpp"
#include "sweep/progress.hpp"
#include "sweep/store.hpp"

namespace amoeba::sweep {

void print_status(const std::filesystem::path& db_file, std::ostream& out) {
  Store store(db_file, Database::Mode::ReadOnly);
  auto& db = store.db();
  {
    auto q = db.prepare("SELECT name, source_path, runs_dir FROM sweep");
    if (q.step()) out << "sweep " << q.text(0) << " (" << q.text(1) << ")\nruns in " << q.text(2) << "\n";
  }
  int total = 0, left = 0;
  const auto counts = store.counts();
  for (const auto& [state, n] : counts) {
    total += n;
    if (state != "finished" && state != "failed") left += n;
  }
  out << "points: " << total;
  for (const char* state : {"finished", "failed", "running", "analyzing", "interrupted", "pending"})
    if (auto it = counts.find(state); it != counts.end()) out << ", " << it->second << " " << state;
  out << "\n";

  int workers = 0;
  auto orch = db.prepare(
      "SELECT pid, host, command, workers, started_at, stopped_at, engine_version FROM orchestrator");
  if (orch.step()) {
    // The row says who ran last; /proc says whether it still runs (same host only).
    const bool alive = !orch.is_null(0) && process_alive(static_cast<pid_t>(orch.integer(0)));
    if (alive) {
      workers = static_cast<int>(orch.integer(3));
      out << "orchestrator: pid " << orch.integer(0) << " on " << orch.text(1) << " ("
          << orch.text(2) << ", " << workers << " workers, since " << orch.text(4) << ")\n";
    } else {
      out << "orchestrator: none running (last: " << orch.text(2) << " started " << orch.text(4)
          << (orch.is_null(5) ? ", did not stop cleanly: amoeba resume continues it"
                              : ", stopped " + orch.text(5))
          << ")\n";
    }
  }
  auto mean = db.prepare("SELECT AVG(wall_seconds) FROM points WHERE sim_status = 'finished'");
  mean.step();
  if (left > 0 && workers > 0 && !mean.is_null(0))
    out << "ETA: " << format_duration(*mean.real(0) * left / workers) << " (" << left
        << " points at " << format_duration(*mean.real(0)) << " each on " << workers
        << " workers)\n";

  auto failed = db.prepare(
      "SELECT point_id, axes_json, attempts, reason FROM points WHERE state = 'failed' "
      "ORDER BY ordinal");
  bool header = false;
  while (failed.step()) {
    if (!header) out << "failures:\n";
    header = true;
    out << "  " << failed.text(0) << " " << failed.text(1) << " attempts=" << failed.integer(2)
        << ": " << failed.text(3) << "\n";
  }
}

}  // namespace amoeba::sweep
