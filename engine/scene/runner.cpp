#include "scene/runner.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "cli/command.hpp"
#include "input/atomic_file.hpp"
#include "input/format.hpp"
#include "io/checkpoint.hpp"
#include "io/child_process.hpp"
#include "io/diagnostics.hpp"
#include "io/disk_space.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"
#include "scene/progress_file.hpp"
#include "scene/reader.hpp"
#include "scene/simulation.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_stop_signal = 0;
void on_stop_signal(int sig) {
  g_stop_signal = sig;
}

class Progress {
 public:
  Progress(bool quiet, double t0, double end) : quiet_(quiet), t0_(t0), end_(end) {}
  void update(double t, long step, double dt, const std::string& why) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (since < 2.0 && t < end_) return;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double rate = (step - last_step_) / std::max(since, 1e-9);
    const double eta = t > t0_ && wall >= 1 ? wall * (end_ - t) / (t - t0_) : -1;
    std::fprintf(stderr, "t = %.4g / %.4g s  dt = %.3g s  %.0f steps/s  ETA %s  (dt: %s)\n", t,
                 end_, dt, rate, format_duration(eta).c_str(), why.c_str());
    last_ = now;
    last_step_ = step;
  }

 private:
  bool quiet_;
  double t0_, end_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
  long last_step_ = 0;
};

// True once t has reached the n-th multiple of `interval` (within round-off of landing on it).
bool reached(double t, long n, double interval) {
  const double target = n * interval;
  return t >= target - 1e-9 * std::max(1.0, std::abs(target));
}

// A checkpoint's time and counters must belong to this scene's cadence: counters far behind t
// would make the first sample() write millions of catch-up rows. A run extended past the
// scene's end (--until) may have a checkpoint up to that time.
void check_fits(const Scene& scene, double t, const OutputProgress& p, double end) {
  const OutputPolicy& out = scene.output;
  const auto behind = [&](long done, double interval) {
    return done * interval < t - 2 * interval;
  };
  if (!(t <= std::max(scene.time.end, end) * (1 + 1e-9)) ||
      behind(p.series_done, out.series_interval) ||
      behind(p.snapshots_done, out.snapshot_interval) ||
      behind(p.checkpoints_done, out.checkpoint_interval))
    throw h5::Error("checkpoint time and counters do not fit the scene's output cadence");
}

int run(const Scene& scene, Simulation& sim, const RunOptions& o, OutputProgress progress,
        bool fresh) {
  State& s = sim.state();
  // Where this invocation stops (never before where it starts: a resumed run already past an
  // earlier --until just reports its state).
  const double end = std::max(o.until.value_or(scene.time.end), s.t);
  const OutputPolicy& out = scene.output;
  const std::string dir = o.dir;
  RunFile file((fs::path(dir) / "run.h5").string());
  const std::string checkpoint = (fs::path(dir) / "checkpoint.h5").string();
  std::vector<std::vector<double>> pending;
  double last_dt = 0;

  auto flush = [&] {
    file.append_series(pending);
    progress.series_rows += pending.size();
    pending.clear();
  };
  auto sample = [&] {
    while (reached(s.t, progress.series_done, out.series_interval)) {
      pending.push_back(sample_series(s, last_dt, progress.memory));
      ++progress.series_done;
    }
    if (reached(s.t, progress.snapshots_done, out.snapshot_interval)) {
      flush();
      file.append_snapshot(s);
      ++progress.snapshot_rows;
      while (reached(s.t, progress.snapshots_done, out.snapshot_interval))
        ++progress.snapshots_done;
    }
  };
  auto save_checkpoint = [&] {
    flush();
    write_checkpoint(checkpoint, s, progress);
  };

  if (fresh) sample();
  Progress bar(o.quiet, s.t, end);
  ProgressFile progress_file(dir, s.t, end);
  progress_file.running(s.t, s.step, last_dt);
  try {
    while (!reached(s.t, 1, end)) {
      if (g_stop_signal) {
        save_checkpoint();
        file.set_status("interrupted", "");
        file.write_xdmf((fs::path(dir) / "run.xdmf").string());
        progress_file.outcome("interrupted", s.t, s.step, last_dt, "");
        std::fprintf(stderr,
                     "amoeba run: stopped by signal %d at t = %.6g s; resume with "
                     "amoeba run --resume %s\n",
                     int(g_stop_signal), s.t, dir.c_str());
        return kExitInterrupted;
      }
      const double t_stop =
          std::min({progress.series_done * out.series_interval,
                    progress.snapshots_done * out.snapshot_interval,
                    (progress.checkpoints_done + 1) * out.checkpoint_interval, end});
      last_dt = sim.next_dt(t_stop);
      sim.step(last_dt);
      sample();
      if (reached(s.t, progress.checkpoints_done + 1, out.checkpoint_interval)) {
        ++progress.checkpoints_done;
        save_checkpoint();
      }
      bar.update(s.t, s.step, last_dt, sim.dt_reason());
      progress_file.running(s.t, s.step, last_dt);
    }
  } catch (const Instability& e) {
    flush();
    file.set_status("unstable", e.what());
    file.write_effect_stats(sim.effect_stats());
    file.write_step_stats(sim.step_log().summary());
    file.write_xdmf((fs::path(dir) / "run.xdmf").string());
    progress_file.outcome("unstable", s.t, s.step, last_dt, e.what(), cause_name(e.cause));
    std::fprintf(stderr, "amoeba run: unstable: %s\n", e.what());
    return kExitUnstable;
  }
  // The end state is checkpointed too, so that the run can be continued (--until) later.
  save_checkpoint();
  // Short of the scene's end (--until) the run is paused; at or past it, finished.
  const char* state = reached(s.t, 1, scene.time.end) ? "finished" : "paused";
  file.set_status(state, "");
  file.write_effect_stats(sim.effect_stats());
  file.write_step_stats(sim.step_log().summary());
  file.write_xdmf((fs::path(dir) / "run.xdmf").string());
  progress_file.outcome(state, s.t, s.step, last_dt, "");
  if (!o.quiet) {
    std::fprintf(stderr, "amoeba run: %s t = %.6g s in %ld steps; time per effect:\n", state, s.t,
                 s.step);
    for (const auto& [name, tc] : sim.schedule().timings())
      std::fprintf(stderr, "  %-16s %9.3f s  %ld calls\n", name.c_str(), tc.first, tc.second);
    const nlohmann::json steps = sim.step_log().summary();
    const double n = std::max(1.0, steps["steps"].get<double>());
    auto shares = [&](const char* title, double median, const nlohmann::json& counts) {
      std::fprintf(stderr, "%s: median %.3g s; set by:\n", title, median);
      for (const auto& [name, count] : counts.items())
        std::fprintf(stderr, "  %-24s %5.1f %% of steps\n", name.c_str(),
                     100 * count.get<double>() / n);
    };
    shares("dt", steps["dt_median"].get<double>(), steps["limited_by"]);
    shares("dt the stability limits alone allow", steps["stability_dt_median"].get<double>(),
           steps["stability_limited_by"]);
  }
  return kExitOk;
}

}  // namespace

std::unique_ptr<Simulation> build_simulation(const Scene& scene) {
  try {
    return std::make_unique<Simulation>(scene);
  } catch (const Instability& e) {
    throw InputError(std::string("scene: initial state is invalid: ") + e.what());
  }
}

Scene validate_scene(const nlohmann::json& scene, const std::string& base_dir) {
  Scene s = load_scene(scene, base_dir);
  build_simulation(s);
  return s;
}

int run_scene(const RunOptions& o) {
  // From the start: a stop signal that arrives while the scene loads is honoured at the first
  // step (checkpoint, exit 4), never a kill mid-way.
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  const fs::path dir(o.dir);
  const fs::path scene_path = o.resume ? dir / "scene.json" : fs::path(o.scene_path);
  // Everything that can be wrong with the input is checked before anything is written.
  std::unique_ptr<Scene> scene;
  std::unique_ptr<Simulation> sim;
  try {
    if (o.resume && !fs::exists(scene_path))
      throw InputError(o.dir + ": not a run directory (no scene.json)");
    scene = std::make_unique<Scene>(load_scene_file(scene_path.string()));
    sim = build_simulation(*scene);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "amoeba run: out of memory while building the simulation (grid N = %d)\n",
                 scene ? scene->grid.N : 0);
    return kExitOutOfMemory;
  }
  try {
    OutputProgress progress;
    const std::string checkpoint = (dir / "checkpoint.h5").string();
    RunFile file((dir / "run.h5").string());
    bool resumed = false;
    if (o.resume) {
      try {
        resumed = read_checkpoint(checkpoint, sim->state(), progress);
        // HDF5 can crash, not fail, opening a run file that a lost write damaged (it is written
        // in place, unlike the sealed checkpoint): a child tries first, and if it dies or
        // fails the run starts afresh instead of crashing at every resume.
        const double t_checkpoint = sim->state().t;
        if (resumed && !succeeds_in_a_child([&] {
              file.check_rows(progress.series_rows, progress.snapshot_rows, t_checkpoint);
            }))
          throw h5::Error("run.h5 is damaged or does not hold what the checkpoint says");
        if (resumed) {
          // A run extended past time.end is continued only as far as the caller says: never
          // cut back (the checkpoint is the only copy of that state), never restarted.
          const double t = sim->state().t, until = o.until.value_or(0);
          if (std::isfinite(t) && t > std::max(scene->time.end, until) * (1 + 1e-9)) {
            std::fprintf(stderr,
                         "--until: the checkpoint of %s is at t = %.6g s, past time.end = %.6g s "
                         "and past --until; give --until >= %.6g\n",
                         o.dir.c_str(), t, scene->time.end, t);
            return kExitBadInput;
          }
          check_fits(*scene, t, progress, until);
        }
        if (resumed) file.truncate(progress.series_rows, progress.snapshot_rows, sim->state().t);
      } catch (const h5::Error& e) {
        // A damaged checkpoint or run file is not fatal: the scene is known, start over.
        std::fprintf(stderr, "amoeba run: cannot resume %s (%s); starting afresh from t = 0\n",
                     o.dir.c_str(), e.what());
        resumed = false;
        progress = OutputProgress{};
        sim = std::make_unique<Simulation>(*scene);
      }
    }
    if (resumed) {
      file.set_status("running", "");
      return run(*scene, *sim, o, progress, false);
    }
    fs::create_directories(dir);
    if (!o.resume) {
      // Checked: on a full disk an unchecked write left an empty scene.json, and the point's
      // next attempt was refused as a bad scene.
      write_atomically(dir / "scene.json", sim->resolved().dump(2) + "\n", false);
    }
    fs::remove(checkpoint);
    file.create(sim->resolved(), sim->state(), scene->output.snapshots);
    return run(*scene, *sim, o, progress, true);
  } catch (const std::runtime_error& e) {  // h5::Error, filesystem_error: I/O, not the input
    if (disk_is_full(dir)) {
      // Every write is checked and the checkpoint sealed, so the run resumes whole.
      std::fprintf(stderr,
                   "amoeba run: the disk is full (%s: %s); free space, then amoeba run --resume "
                   "%s\n",
                   o.dir.c_str(), e.what(), o.dir.c_str());
      return kExitDiskFull;
    }
    std::fprintf(stderr, "amoeba run: %s\n", e.what());
    return kExitFailure;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "amoeba run: out of memory at t = %.6g s\n", sim->state().t);
    return kExitOutOfMemory;
  }
}

}  // namespace amoeba
