#include "sweep/orchestrator/orchestrator.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "amoeba/version.hpp"
#include "cli/command.hpp"
#include "sweep/backends/backend.hpp"
#include "sweep/orchestrator/lock.hpp"
#include "sweep/orchestrator/policy.hpp"
#include "sweep/orchestrator/progress.hpp"
#include "sweep/orchestrator/rate.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/plan/plan_check.hpp"
#include "sweep/process/pool.hpp"
#include "sweep/process/stop_signals.hpp"
#include "sweep/refine/refine_points.hpp"
#include "sweep/store/store.hpp"
#include "sweep/task/run_progress.hpp"
#include "sweep/task/task.hpp"
#include "sweep/task/task_result.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

std::string engine_version() {
  return std::string(kGitDescribe) + " (" + kBuildFlags + ")";
}

namespace {

// The scene an attempt hands the engine: the planned one, at the preset the point has reached
// (a finer one after a numerical instability).
nlohmann::json scene_at_preset(const PointRow& row) {
  nlohmann::json scene = row.scene;
  if (row.preset) scene["preset"] = *row.preset;
  return scene;
}

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

class Orchestrator {
 public:
  Orchestrator(Mode mode, const Options& options, Store& store, Limits limits,
               std::unique_ptr<Backend> backend, std::optional<Plan> refine_plan)
      : mode_(mode),
        opt_(options),
        store_(store),
        limits_(limits),
        version_(engine_version()),
        backend_(std::move(backend)),
        refine_plan_(std::move(refine_plan)) {}

  int run();

 private:
  struct Active {
    PointRow row;
    TaskRow task;
    std::optional<Clock::time_point> ended_at;  // its task ended; the result may lag
  };

  void recover();
  void fill_queue();
  void launch_next();
  void collect(bool scan_running);
  // `recovered`: the attempt is an earlier orchestrator's, settled at start-up; what it met
  // (a full disk) says nothing about the disk now, so it does not stop this sweep.
  void settle(Active& a, std::optional<TaskResult> result, bool recovered = false);
  void observe_progress();
  bool refine();
  ProgressState progress_state();
  std::string new_launch_id();
  // Asks every task to checkpoint and stop, and stops launching; after the grace period they
  // are killed.
  void request_stop();

  Mode mode_;
  Options opt_;
  Store& store_;
  Limits limits_;
  std::string version_;
  std::unique_ptr<Backend> backend_;
  std::optional<Plan> refine_plan_;  // set with --refine: the coarse kC and k_sigma axes
  std::deque<PointRow> queue_;
  std::map<std::string, Active> active_;
  bool stopping_ = false;
  std::optional<Clock::time_point> kill_at_;  // when tasks asked to stop are killed
  Throughput throughput_;
  int launches_ = 0;
  Clock::time_point started_ = Clock::now();
};

void Orchestrator::request_stop() {
  stopping_ = true;
  backend_->stop(false);
  kill_at_ = Clock::now() + seconds(opt_.stop_grace_s);
}

std::string Orchestrator::new_launch_id() {
  // Unique per launch, also across orchestrators of the same database (it names Slurm jobs).
  const std::string now = utc_now();
  std::string stamp;
  for (char c : now)
    if (c != '-' && c != ':') stamp += c;
  return stamp + "-" + std::to_string(getpid()) + "-" + std::to_string(++launches_);
}

void Orchestrator::recover() {
  const auto tasks = store_.tasks();
  std::map<std::string, TaskRow> by_point;
  for (const auto& t : tasks) by_point[t.point_id] = t;
  // Tasks of a kind that dies with its orchestrator (and workers of an earlier build, which left
  // no task row) are orphans: killed before their points start again.
  const auto in_flight = store_.rows_in({PointState::Running, PointState::Analyzing});
  std::vector<fs::path> orphan_dirs;
  for (const auto& row : in_flight)
    if (const auto t = by_point.find(row.id);
        t == by_point.end() || !backend_kind(t->second.backend).tasks_outlive_orchestrator)
      orphan_dirs.push_back(row.run_dir);
  if (const int killed = kill_leftovers(orphan_dirs); killed > 0)
    std::fprintf(stderr, "%s: killed %d leftover worker process(es) of an earlier orchestrator\n",
                 opt_.db.c_str(), killed);
  for (const auto& row : in_flight) {
    if (by_point.count(row.id)) continue;
    // A point caught running continues from its checkpoint; one caught analysing is
    // analysed again.
    if (row.state == PointState::Running)
      store_.update(row.id, PointState::Interrupted, {{"worker_pid", Value{}}});
    else if (row.worker_pid)
      store_.update(row.id, {{"worker_pid", Value{}}});
  }
  // Which tasks still run, asked of each kind whose tasks outlive their orchestrator. Only the
  // backend of their own kind can watch them.
  std::map<std::string, std::vector<TaskRow>> by_kind;
  for (const auto& t : tasks) by_kind[t.backend].push_back(t);
  std::vector<TaskRow> live;
  for (const auto& [name, rows] : by_kind) {
    const BackendKind& kind = backend_kind(name);
    if (!kind.tasks_outlive_orchestrator) continue;
    const auto running = kind.still_running(rows);
    if (!running.empty() && &kind != &backend_->kind())
      throw InputError("--backend: " + std::to_string(running.size()) + " point(s) are held by " +
                       name + " tasks still queued or running (launch " + running.front().launch +
                       "); use --backend " + name + ", or cancel them first");
    live.insert(live.end(), running.begin(), running.end());
  }
  backend_->adopt(live);
  std::set<std::string> live_ids;
  for (const auto& t : live) live_ids.insert(t.point_id);
  for (const auto& t : tasks) {
    auto row = store_.row(t.point_id);
    if (!row) continue;
    Active a{*row, t, Clock::now()};
    if (live_ids.count(t.point_id)) {
      a.ended_at.reset();
      if (!t.analysis_only) throughput_.started(t.point_id, row->sim_end);
      active_[t.point_id] = a;
    } else {
      settle(a, read_task_result(row->run_dir), true);
    }
  }
}

void Orchestrator::fill_queue() {
  if (mode_ == Mode::Collect) return;
  if (mode_ == Mode::Reclassify) store_.mark_for_reanalysis();
  using enum PointState;
  const std::vector<PointState> states = mode_ == Mode::Reclassify
                                             ? std::vector{Analyzing}
                                             : std::vector{Analyzing, Interrupted, Pending};
  // A point may be queued already: recover() settles the tasks an earlier orchestrator left,
  // and one that asks for a retry is queued there. Queued twice, it ran as two tasks in one run
  // directory (seen after a sweep stopped on a full disk).
  std::set<std::string> queued;
  for (const auto& row : queue_) queued.insert(row.id);
  for (const auto& state : states)
    for (auto& row : store_.rows_in({state}))
      if (!active_.count(row.id) && queued.insert(row.id).second) queue_.push_back(std::move(row));
}

void Orchestrator::launch_next() {
  if (stopping_ || queue_.empty() || mode_ == Mode::Collect) return;
  const std::size_t n = std::min(queue_.size(), backend_->room());
  if (n == 0) return;
  const std::string launch = new_launch_id();
  std::vector<Active> batch;
  std::vector<StartedAttempt> attempts;
  std::vector<Launch> launches;
  for (std::size_t i = 0; i < n; ++i) {
    PointRow row = std::move(queue_.front());
    queue_.pop_front();
    const bool analysis_only = row.state == PointState::Analyzing;
    const bool fresh = row.state == PointState::Pending;
    TaskSpec spec{row.id, launch, analysis_only, limits_.timeout_s, opt_.engine, std::nullopt, 0};
    spec.memory_mb = limits_.memory_mb;
    if (limits_.run_length && row.sim_end > 0) {  // the plan made sure every point has an end
      spec.run_length = limits_.run_length;
      spec.end = row.sim_end;
    }
    prepare_task(row.run_dir, spec, scene_at_preset(row), fresh);
    TaskRow task{row.id, launch, backend_->slot(i), backend_->kind().name, "", analysis_only};
    const int tries = row.attempts + (fresh ? 1 : 0);
    attempts.push_back(
        {row.id, analysis_only ? PointState::Analyzing : PointState::Running, tries, task});
    launches.push_back({row.id, row.run_dir});
    row.attempts = tries;
    batch.push_back({std::move(row), task, {}});
  }
  store_.start_attempts(attempts, version_);
  std::vector<std::string> handles;
  try {
    handles = backend_->start(launch, launches);
  } catch (...) {
    // Nothing started: every point goes back to where it was.
    for (auto& a : batch)
      store_.settle(a.row.id, launch, a.row.state,
                    {{"attempts", a.row.attempts - (a.row.state == PointState::Pending ? 1 : 0)}});
    throw;
  }
  std::vector<std::pair<std::string, std::string>> named;
  for (std::size_t i = 0; i < batch.size(); ++i) named.emplace_back(batch[i].row.id, handles[i]);
  store_.set_handles(named, backend_->kind().handles_are_pids);
  for (auto& a : batch) {
    if (!a.task.analysis_only) throughput_.started(a.row.id, a.row.sim_end);
    const std::string id = a.row.id;
    active_[id] = std::move(a);
  }
}

void Orchestrator::settle(Active& a, std::optional<TaskResult> result, bool recovered) {
  if (result && (result->launch != a.task.launch || result->point != a.row.id))
    result.reset();  // an earlier attempt's file: says nothing about this one
  const Transition t =
      decide(result, a.task.analysis_only, a.row.attempts, limits_, stopping_, a.row.preset);
  throughput_.ended(
      a.row.id, result && result->simulation.ok(),
      result && result->t_reached > 0 ? std::optional(result->t_reached) : std::nullopt);
  if (!store_.settle(a.row.id, a.task.launch, t.state, t.fields)) return;
  if (!t.note.empty() && !(stopping_ && !result))
    std::fprintf(stderr, "\npoint %s: %s\n", a.row.id.c_str(), t.note.c_str());
  if (t.stop_sweep && !stopping_ && !recovered) {
    std::fprintf(stderr, "\nstopping: the disk is full; free space, then amoeba resume --db %s\n",
                 opt_.db.c_str());
    request_stop();
  }
  if (t.retry)
    if (auto again = store_.row(a.row.id)) queue_.push_back(std::move(*again));  // its new preset
}

void Orchestrator::collect(bool scan_running) {
  const auto now = Clock::now();
  for (const auto& id : backend_->ended())
    if (auto it = active_.find(id); it != active_.end() && !it->second.ended_at)
      it->second.ended_at = now;
  for (auto it = active_.begin(); it != active_.end();) {
    Active& a = it->second;
    if (!a.ended_at && !scan_running) {
      ++it;
      continue;
    }
    auto result = read_task_result(a.row.run_dir);
    const bool ours = result && result->launch == a.task.launch;
    if (ours || (a.ended_at && now - *a.ended_at >= seconds(backend_->result_grace_s()))) {
      settle(a, ours ? result : std::nullopt);
      it = active_.erase(it);
    } else {
      ++it;
    }
  }
}

// Once every point has ended: the points refinement asks for, queued; false if none.
bool Orchestrator::refine() {
  if (!refine_plan_ || stopping_ || !active_.empty() || !queue_.empty()) return false;
  const auto more = refinement_points(store_.db(), *refine_plan_, opt_.refine_levels);
  if (more.empty()) return false;
  check_points(*refine_plan_, more, Store::runs_dir_for(opt_.db));
  const int added = store_.add_points(more, Store::runs_dir_for(opt_.db));
  std::fprintf(stderr, "\nrefinement: %d new point(s) in cells whose corners differ\n", added);
  fill_queue();
  return added > 0;
}

void Orchestrator::observe_progress() {
  for (const auto& [id, a] : active_)
    if (!a.task.analysis_only)
      if (const auto p = read_run_progress(a.row.run_dir))
        throughput_.observed(id, p->t_start, p->t);
}

ProgressState Orchestrator::progress_state() {
  ProgressState s;
  for (const auto& [state, n] : store_.counts()) {
    s.total += n;
    if (state == PointState::Finished) s.done += n;
    if (state == PointState::Failed) s.failed += n;
  }
  s.running = static_cast<int>(active_.size());
  const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
  double remaining = throughput_.remaining_in_flight_s();
  for (const auto& row : queue_) remaining += row.sim_end;
  const Estimate e = estimate(throughput_.simulated_s(), wall, remaining);
  s.sim_rate = e.sim_rate;
  s.eta_s = e.eta_s;
  return s;
}

int Orchestrator::run() {
  recover();
  fill_queue();
  const bool outlive = backend_->kind().tasks_outlive_orchestrator;
  if (mode_ != Mode::Collect)
    std::fprintf(stderr, "%s: %zu point(s) to %s %s; runs in %s\n", opt_.db.string().c_str(),
                 queue_.size(), mode_ == Mode::Reclassify ? "analyse" : "run",
                 backend_->describe().c_str(), Store::runs_dir_for(opt_.db).string().c_str());
  Progress progress(opt_.progress && mode_ != Mode::Collect);
  int seen_stops = 0;
  Clock::time_point last_progress{}, last_scan = Clock::now();
  const bool watch = mode_ != Mode::Collect && (opt_.wait || !outlive);
  for (;;) {
    const bool scan = backend_->result_scan_s() > 0 &&
                      Clock::now() - last_scan >= seconds(backend_->result_scan_s());
    if (scan) last_scan = Clock::now();
    collect(scan);
    if (StopSignals::requests() != seen_stops) {
      seen_stops = StopSignals::requests();
      if (!stopping_) {
        std::fprintf(stderr, "\nstopping: asking %zu task(s) to checkpoint\n", active_.size());
        request_stop();
      } else {
        kill_at_ = Clock::now();
      }
    }
    if (kill_at_ && Clock::now() >= *kill_at_) backend_->stop(true);
    launch_next();
    if (Clock::now() - last_progress > std::chrono::milliseconds(1000)) {
      observe_progress();
      progress.show(progress_state());
      last_progress = Clock::now();
    }
    if (refine()) continue;
    if (!watch && queue_.empty()) break;
    if (stopping_ && outlive) break;
    if (active_.empty() && (stopping_ || queue_.empty())) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto final_state = progress_state();
  progress.finish(final_state);
  if (!active_.empty() && outlive) {
    std::fprintf(stderr,
                 "%zu point(s) are in %s tasks; watch with amoeba status --db %s, gather with "
                 "amoeba collect (or amoeba resume --backend %s)\n",
                 active_.size(), backend_->kind().name.c_str(), opt_.db.c_str(),
                 backend_->kind().name.c_str());
    return stopping_ ? kExitInterrupted : kExitOk;
  }
  if (stopping_) {
    std::fprintf(stderr, "stopped; continue with: amoeba resume --db %s\n", opt_.db.c_str());
    return kExitInterrupted;
  }
  auto counts = store_.counts();
  const int left =
      counts[PointState::Interrupted] + counts[PointState::Pending] + counts[PointState::Analyzing];
  const int failed = store_.failures_not_ill_posed();
  const int ill_posed = final_state.failed - failed;
  std::fprintf(stderr, "%d finished, %d failed%s%s\n", final_state.done, final_state.failed,
               ill_posed ? (" (" + std::to_string(ill_posed) +
                            " ill-posed: stopped by the model, an outcome)")
                               .c_str()
                         : "",
               final_state.failed ? "; amoeba status --db ... lists the reasons" : "");
  if (left > 0 && mode_ != Mode::Collect) {
    std::fprintf(stderr,
                 "%d point(s) interrupted from outside; continue with: amoeba resume --db %s\n",
                 left, opt_.db.c_str());
    return kExitInterrupted;
  }
  return failed > 0 ? kExitPointsFailed : kExitOk;
}

// Points simulated by another build are not silently mixed with ours.
bool engine_matches(Store& store, const std::string& ours, bool allowed) {
  bool same = true;
  for (const auto& [version, n] : store.finished_engine_versions()) {
    if (version == ours) continue;
    std::fprintf(stderr,
                 "%s: %d finished point(s) were simulated by engine build '%s', this is '%s'%s\n",
                 allowed ? "note" : "refusing", n, version.c_str(), ours.c_str(),
                 allowed ? "" : "; pass --allow-engine-change to mix them");
    same = false;
  }
  return same || allowed;
}

const char* command_name(Mode mode) {
  switch (mode) {
    case Mode::Sweep:
      return "sweep";
    case Mode::Resume:
      return "resume";
    case Mode::Reclassify:
      return "reclassify";
    case Mode::Collect:
      return "collect";
  }
  return "";
}

std::unique_ptr<Backend> make_backend(const Options& opt, Store& store, Mode mode,
                                      const Limits& limits) {
  const BackendKind* kind = &backend_kind(opt.backend);
  // collect watches nothing and starts nothing: it takes the kind the tasks ran on.
  if (mode == Mode::Collect)
    for (const auto& t : store.tasks())
      if (const BackendKind& k = backend_kind(t.backend); k.tasks_outlive_orchestrator) kind = &k;
  // The task enforces the timeout on each engine process; task_timeout_s only catches a task
  // that hangs.
  return kind->make(BackendConfig{opt.workers, opt.engine, Store::runs_dir_for(opt.db),
                                  2 * limits.timeout_s + 60, opt.slurm});
}

}  // namespace

int orchestrate(Mode mode, const Options& opt) {
  // Validate everything the user gave before touching the disk.
  std::optional<Plan> plan;
  json doc;
  if (mode == Mode::Sweep) {
    try {
      plan = load_plan(opt.sweep_file);
      doc = plan->document;
      if (opt.refine_levels > 0) check_refinable(*plan);
      check_points(*plan, plan->points(), Store::runs_dir_for(opt.db));
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return kExitBadInput;
    }
  } else if (!fs::exists(opt.db)) {
    std::fprintf(stderr, "no database '%s'\n", opt.db.c_str());
    return kExitBadInput;
  }
  // A mistyped --db folder is refused, not created (with all its parents).
  if (const fs::path folder = opt.db.parent_path(); !folder.empty() && !fs::is_directory(folder)) {
    std::fprintf(stderr, "--db: directory '%s' does not exist (create it first)\n", folder.c_str());
    return kExitBadInput;
  }
  try {
    Store::check_file(opt.db);
    auto lock = Lock::try_acquire(Store::lock_path_for(opt.db));
    if (!lock) {
      std::string who = "another orchestrator";
      try {
        Store reader(opt.db, Database::Mode::ReadOnly);
        if (const auto o = reader.orchestrator(); o && o->pid)
          who = "orchestrator pid " + std::to_string(*o->pid) + " on " + o->host + " (" +
                o->command + ", since " + o->started_at + ")";
      } catch (const DbError&) {
      }
      std::fprintf(stderr, "refusing: %s is already working on %s\n", who.c_str(), opt.db.c_str());
      return kExitFailure;
    }
    Store store(opt.db, Database::Mode::ReadWrite);
    if ((mode == Mode::Sweep || mode == Mode::Resume) &&
        !engine_matches(store, engine_version(), opt.allow_engine_change))
      return kExitBadInput;
    const fs::path runs_dir = Store::runs_dir_for(opt.db);
    if (mode == Mode::Sweep) {
      const auto points = plan->points();
      const int added =
          store.save_sweep(*plan, fs::absolute(opt.sweep_file), doc, runs_dir, points);
      std::fprintf(stderr, "sweep '%s': %zu point(s), %d new\n", plan->name.c_str(), points.size(),
                   added);
    }
    fs::create_directories(runs_dir);
    StopSignals signals;
    const Limits limits = store.limits();
    std::optional<Plan> refine_plan;
    if (opt.refine_levels > 0 && (mode == Mode::Sweep || mode == Mode::Resume)) {
      if (!opt.wait)
        throw InputError("--refine: needs the orchestrator to watch the tasks (drop --no-wait)");
      refine_plan = plan ? *plan : refinement_plan(store);
    }
    // Claimed once nothing before the loop can fail: a refusal must not leave the database
    // looking as if an orchestrator had died on it.
    store.claim_orchestrator(command_name(mode), opt.workers, engine_version());
    int rc = kExitFailure;
    try {
      Orchestrator orchestrator(mode, opt, store, limits, make_backend(opt, store, mode, limits),
                                std::move(refine_plan));
      rc = orchestrator.run();
    } catch (...) {
      store.release_orchestrator();
      throw;
    }
    store.release_orchestrator();
    return rc;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace amoeba::sweep
