#include "sweep/orchestrator/status.hpp"

#include <cstdio>
#include <map>
#include <ostream>
#include <set>

#include "sweep/backends/backend.hpp"
#include "sweep/orchestrator/progress.hpp"
#include "sweep/process/pool.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {

namespace {

// What each kind of backend says about its task rows (Slurm: the states of its array tasks).
void print_tasks(Store& store, std::ostream& out) {
  std::map<std::string, std::vector<TaskRow>> by_kind;
  for (const auto& t : store.tasks()) by_kind[backend_kind(t.backend).name].push_back(t);
  for (const BackendKind* kind : backend_kinds())
    if (const auto it = by_kind.find(kind->name); it != by_kind.end())
      out << kind->status_line(it->second);
}

}  // namespace

void print_status(const std::filesystem::path& db_file, std::ostream& out) {
  Store store(db_file, Database::Mode::ReadOnly);
  if (const auto s = store.sweep_summary())
    out << "sweep " << (*s)[0] << " (" << (*s)[1] << ")\nruns in " << (*s)[2] << "\n";
  int total = 0, left = 0;
  const auto counts = store.counts();
  for (const auto& [state, n] : counts) {
    total += n;
    if (state != PointState::Finished && state != PointState::Failed) left += n;
  }
  out << "points: " << total;
  for (const PointState state : kPointStates)
    if (auto it = counts.find(state); it != counts.end())
      out << ", " << it->second << " " << to_string(state);
  out << "\n";
  print_tasks(store, out);

  int workers = 0;
  if (const auto o = store.orchestrator()) {
    // The row says who ran last; /proc says whether it still runs (same host only).
    const bool alive = o->pid && process_alive(static_cast<pid_t>(*o->pid));
    if (alive) {
      workers = o->workers;
      out << "orchestrator: pid " << *o->pid << " on " << o->host << " (" << o->command << ", "
          << workers << " workers, since " << o->started_at << ")\n";
    } else {
      out << "orchestrator: none running (last: " << o->command << " started " << o->started_at
          << (o->stopped_cleanly ? ", stopped " + o->stopped_at
                                 : ", did not stop cleanly: amoeba resume continues it")
          << ")\n";
    }
  }
  if (const auto up = store.preset_escalations(); !up.empty()) {
    out << "re-run at a finer preset after a numerical instability:";
    for (const auto& [step, n] : up) out << " " << n << " (" << step << ")";
    out << "\n";
  }
  // Early stop and extension: only worth a line once some run did not simply go to its end.
  if (const auto lengths = store.run_lengths();
      lengths.size() > 1 || (lengths.size() == 1 && !lengths.count("end"))) {
    double reached = 0, planned = 0;
    out << "run length:";
    for (const auto& [how, n] : lengths) {
      out << " " << n.points << " " << how;
      reached += n.reached;
      planned += n.planned;
    }
    char share[64];
    std::snprintf(share, sizeof share, "%.0f %%", planned > 0 ? 100 * reached / planned : 0.0);
    out << "; simulated " << share << " of the planned time\n";
  }
  const auto mean = store.mean_finished_wall_seconds();
  if (left > 0 && workers > 0 && mean)
    out << "ETA: " << format_duration(*mean * left / workers) << " (" << left << " points at "
        << format_duration(*mean) << " each on " << workers << " workers)\n";

  bool header = false;
  for (const auto& f : store.failures()) {
    if (!header) out << "failures:\n";
    header = true;
    out << "  " << f.id << " " << f.axes << " attempts=" << f.attempts << ": " << f.reason << "\n";
  }
}

}  // namespace amoeba::sweep
