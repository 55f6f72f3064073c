#include "sweep/orchestrator.hpp"

#include <signal.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <thread>

#include "amoeba/version.hpp"
#include "app/command.hpp"
#include "sweep/lock.hpp"
#include "sweep/plan.hpp"
#include "sweep/pool.hpp"
#include "sweep/progress.hpp"
#include "sweep/rate.hpp"
#include "sweep/store.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

std::string engine_version() { return std::string(kGitDescribe) + " (" + kBuildFlags + ")"; }

namespace {

// Count of SIGINT/SIGTERM received: the first stops cleanly, the second stops at once.
volatile std::sig_atomic_t g_stop_requests = 0;
extern "C" void on_stop_signal(int) { g_stop_requests = g_stop_requests + 1; }

class StopSignals {
 public:
  StopSignals() {
    g_stop_requests = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

// The last lines of what a job wrote to `file` since `offset` (its own attempt only).
std::string tail_of(const fs::path& file, std::uintmax_t offset, std::size_t max_bytes = 2000) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uintmax_t>(in.tellg());
  const std::uintmax_t from = std::max(offset, size > max_bytes ? size - max_bytes : 0);
  in.seekg(static_cast<std::streamoff>(from));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }
std::string last_line(const std::string& text) {
  const auto nl = text.rfind('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

// The simulated time of this attempt's last progress line in `log` (written from `offset` on).
std::optional<double> progress_time_in(const fs::path& log, std::uintmax_t offset) {
  std::ifstream in(log, std::ios::binary);
  if (!in) return std::nullopt;
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uintmax_t>(in.tellg());
  const std::uintmax_t from = std::max(offset, size > 400 ? size - 400 : 0);
  in.seekg(static_cast<std::streamoff>(from));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return last_progress_time(text, from == offset);
}

std::uintmax_t size_or_zero(const fs::path& file) {
  std::error_code ec;
  const auto n = fs::file_size(file, ec);
  return ec ? 0 : n;
}

// A fresh start (a first attempt, or a retry: a failed attempt's checkpoint is not trusted)
// begins in an empty folder. The log stays, so the history of every attempt is in one file.
void clear_run_dir(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().filename() != "log.txt") fs::remove_all(entry.path(), ec);
}

class Orchestrator {
 public:
  Orchestrator(Mode mode, const Options& options, Store& store, Limits limits)
      : mode_(mode), opt_(options), store_(store), limits_(limits), version_(engine_version()) {}

  int run();

 private:
  enum class Phase { Simulate, Analyze };
  struct Active {
    PointRow row;
    Phase phase;
    std::uintmax_t log_offset = 0;
    std::optional<double> t_first, t_last;  // simulated time seen in this attempt's log
  };

  void recover();
  void fill_queue();
  void launch_next();
  void launch_simulation(PointRow row);
  void launch_analysis(Active& active, Fields fields);
  void handle(const Outcome& o);
  bool handle_simulation(Active& a, const Outcome& o);  // true: the point moved on to analysis
  void handle_analysis(Active& a, const Outcome& o);
  void attempt_failed(Active& a, const Outcome& o, const std::string& tail,
                      const std::string& status, const std::string& reason, bool retryable);
  ProgressState progress_state();

  Mode mode_;
  Options opt_;
  Store& store_;
  Limits limits_;
  std::string version_;
  Pool pool_;
  std::deque<PointRow> queue_;
  std::map<std::string, Active> active_;
  bool stopping_ = false;
  double simulated_s_ = 0;  // simulated seconds completed by this orchestrator
  Clock::time_point started_ = Clock::now();
};

void Orchestrator::recover() {
  const int killed = kill_leftovers(Store::runs_dir_for(opt_.db));
  if (killed > 0)
    std::fprintf(stderr, "%s: killed %d leftover worker process(es) of an earlier orchestrator\n",
                 opt_.db.c_str(), killed);
  // A point caught running continues from its checkpoint; one caught analysing is analysed again.
  for (const auto& row : store_.rows_in({"running"}))
    store_.update(row.id, {{"state", "interrupted"}, {"worker_pid", Value{}}});
  for (const auto& row : store_.rows_in({"analyzing"}))
    if (row.worker_pid) store_.update(row.id, {{"worker_pid", Value{}}});
}

void Orchestrator::fill_queue() {
  if (mode_ == Mode::Reclassify) {
    auto& db = store_.db();
    db.transaction([&] {
      db.exec(
          "UPDATE points SET state = 'analyzing', updated_at = strftime('%Y-%m-%dT%H:%M:%SZ') "
          "WHERE sim_status = 'finished' AND state IN ('finished', 'failed')");
    });
    for (auto& row : store_.rows_in({"analyzing"})) queue_.push_back(std::move(row));
    return;
  }
  for (const char* state : {"analyzing", "interrupted", "pending"})
    for (auto& row : store_.rows_in({state})) queue_.push_back(std::move(row));
}

void Orchestrator::launch_next() {
  while (!stopping_ && !queue_.empty() && pool_.size() < static_cast<std::size_t>(opt_.workers)) {
    PointRow row = std::move(queue_.front());
    queue_.pop_front();
    if (row.state == "analyzing") {
      auto& a = active_[row.id] = Active{row, Phase::Analyze, 0, {}, {}};
      launch_analysis(a, {});
    } else {
      launch_simulation(std::move(row));
    }
  }
}

void Orchestrator::launch_simulation(PointRow row) {
  const fs::path& dir = row.run_dir;
  fs::create_directories(dir);
  // `run --resume` needs the engine's own scene.json (and uses checkpoint.h5 if present).
  const bool resume = row.state == "interrupted" && fs::exists(dir / "scene.json");
  if (!resume) clear_run_dir(dir);
  const fs::path input = dir / "input.json";
  std::ofstream(input) << row.scene.dump(2) << "\n";
  std::vector<std::string> argv = {opt_.engine.string(), "run"};
  if (resume)
    argv.insert(argv.end(), {"--resume", dir.string()});
  else
    argv.insert(argv.end(), {input.string(), "--out", dir.string()});
  const fs::path log = dir / "log.txt";
  const auto offset = size_or_zero(log);
  const pid_t pid = pool_.start(Job{row.id, argv, dir / "run.stdout", log, limits_.timeout_s});
  const int attempts = row.attempts + (row.state == "pending" ? 1 : 0);
  store_.update(row.id, {{"state", "running"},
                         {"worker_pid", std::int64_t{pid}},
                         {"attempts", attempts},
                         {"engine_version", version_}});
  row.attempts = attempts;
  const std::string id = row.id;  // the right-hand side below runs first and moves row away
  // A fresh run starts at t = 0; a resumed one wherever its checkpoint was.
  active_[id] = Active{std::move(row), Phase::Simulate, offset,
                       resume ? std::nullopt : std::optional<double>(0.0), {}};
}

void Orchestrator::launch_analysis(Active& a, Fields fields) {
  const fs::path& dir = a.row.run_dir;
  const pid_t pid = pool_.start(Job{a.row.id,
                                    {opt_.engine.string(), "analyze", (dir / "run.h5").string()},
                                    dir / "analysis.json", dir / "analysis.log",
                                    limits_.timeout_s});
  a.phase = Phase::Analyze;
  a.log_offset = 0;
  fields.insert(fields.end(), {{"state", "analyzing"}, {"worker_pid", std::int64_t{pid}}});
  store_.update(a.row.id, fields);
}

void Orchestrator::handle(const Outcome& o) {
  const auto it = active_.find(o.key);
  const bool still_active = it->second.phase == Phase::Simulate
                                ? handle_simulation(it->second, o)
                                : (handle_analysis(it->second, o), false);
  if (!still_active) active_.erase(it);
}

bool Orchestrator::handle_simulation(Active& a, const Outcome& o) {
  const fs::path& dir = a.row.run_dir;
  const std::string tail = tail_of(dir / "log.txt", a.log_offset);
  const std::int64_t exit_code = o.signaled ? -o.code : o.code;
  if (o.ok()) {
    // What this attempt simulated; unknown (not counted) for a resume that printed no progress.
    if (a.t_first) simulated_s_ += std::max(0.0, a.row.sim_end - *a.t_first);
    Fields fields = {{"sim_status", "finished"}, {"exit_code", exit_code},
                     {"wall_seconds", o.wall_s}, {"reason", Value{}}, {"log_tail", Value{}}};
    if (stopping_) {
      fields.insert(fields.end(), {{"state", "analyzing"}, {"worker_pid", Value{}}});
      store_.update(a.row.id, fields);
      return false;
    }
    launch_analysis(a, fields);
    return true;
  }
  if (stopping_ && !o.timed_out && (o.code == kExitInterrupted || o.signaled)) {
    // Stopped by us: the checkpoint (if the engine got to write one) is where it continues.
    store_.update(a.row.id, {{"state", "interrupted"}, {"worker_pid", Value{}},
                             {"sim_status", "interrupted"}, {"exit_code", exit_code}});
    return false;
  }
  const bool exited = !o.signaled;
  if (o.timed_out)
    attempt_failed(a, o, tail, "timeout",
                   "timeout: no result after " + format_duration(limits_.timeout_s) +
                       " wall (killed)",
                   true);
  else if (exited && o.code == kExitBadInput)
    // The engine rejected the scene: the same scene would be rejected again.
    attempt_failed(a, o, tail, "bad_scene", "bad scene: " + first_line(tail), false);
  else if (exited && o.code == kExitUnstable)
    attempt_failed(a, o, tail, "unstable", "unstable: " + last_line(tail), true);
  else if (exited && o.code == kExitInterrupted)
    attempt_failed(a, o, tail, "interrupted", "interrupted by a signal from outside the sweep",
                   true);
  else
    attempt_failed(a, o, tail, "crashed", "crashed: " + o.describe(), true);
  return false;
}

void Orchestrator::attempt_failed(Active& a, const Outcome& o, const std::string& tail,
                                  const std::string& status, const std::string& reason,
                                  bool retryable) {
  const bool retry = retryable && a.row.attempts <= limits_.max_retries;
  Fields fields = {{"state", retry ? "pending" : "failed"},
                   {"worker_pid", Value{}},
                   {"sim_status", status},
                   {"exit_code", std::int64_t{o.signaled ? -o.code : o.code}},
                   {"reason", reason},
                   {"log_tail", tail}};
  store_.update(a.row.id, fields);
  std::fprintf(stderr, "\npoint %s attempt %d: %s%s\n", a.row.id.c_str(), a.row.attempts,
               reason.c_str(), retry ? " (will retry)" : "");
  if (retry) {
    a.row.state = "pending";
    queue_.push_back(a.row);
  }
}

void Orchestrator::handle_analysis(Active& a, const Outcome& o) {
  const fs::path& dir = a.row.run_dir;
  if (stopping_ && !o.ok()) {
    store_.update(a.row.id, {{"worker_pid", Value{}}});  // analysed again on resume
    return;
  }
  std::string reason;
  json result;
  if (o.timed_out) {
    reason = "analysis: no result after " + format_duration(limits_.timeout_s) + " wall (killed)";
  } else if (!o.ok()) {
    reason = "analysis failed: " + o.describe() + ": " + last_line(tail_of(dir / "analysis.log", 0));
  } else {
    std::ifstream in(dir / "analysis.json");
    result = json::parse(in, nullptr, false);
    if (result.is_discarded() || !result.is_object())
      reason = "analysis: output is not a JSON object";
  }
  if (!reason.empty()) {
    store_.update(a.row.id, {{"state", "failed"}, {"worker_pid", Value{}}, {"reason", reason},
                             {"log_tail", tail_of(dir / "analysis.log", 0)}});
    std::fprintf(stderr, "\npoint %s: %s\n", a.row.id.c_str(), reason.c_str());
    return;
  }
  Fields fields = analysis_fields(result);
  fields.insert(fields.end(), {{"state", "finished"}, {"worker_pid", Value{}},
                               {"reason", Value{}}, {"log_tail", Value{}}});
  store_.update(a.row.id, fields);
}

ProgressState Orchestrator::progress_state() {
  ProgressState s;
  for (const auto& [state, n] : store_.counts()) {
    s.total += n;
    if (state == "finished") s.done += n;
    if (state == "failed") s.failed += n;
  }
  s.running = static_cast<int>(pool_.size());
  const double wall = std::chrono::duration<double>(Clock::now() - started_).count();
  double remaining = 0, in_flight = 0;
  for (const auto& row : queue_) remaining += row.sim_end;
  for (auto& [id, a] : active_) {
    if (a.phase != Phase::Simulate) continue;
    if (auto t = progress_time_in(a.row.run_dir / "log.txt", a.log_offset)) {
      if (!a.t_first) a.t_first = t;
      a.t_last = std::max(*t, a.t_last.value_or(*t));
    }
    // A resumed attempt counts from its first progress line, not from 0.
    if (a.t_first && a.t_last) in_flight += std::max(0.0, *a.t_last - *a.t_first);
    remaining += std::max(0.0, a.row.sim_end - a.t_last.value_or(0));
  }
  const Estimate e = estimate(simulated_s_ + in_flight, wall, remaining);
  s.sim_rate = e.sim_rate;
  s.eta_s = e.eta_s;
  return s;
}

int Orchestrator::run() {
  recover();
  fill_queue();
  std::fprintf(stderr, "%s: %zu point(s) to %s with %d worker(s); runs in %s\n",
               opt_.db.string().c_str(), queue_.size(),
               mode_ == Mode::Reclassify ? "analyse" : "run", opt_.workers,
               Store::runs_dir_for(opt_.db).string().c_str());
  Progress progress(opt_.progress);
  int seen_stops = 0;
  std::optional<Clock::time_point> kill_at;
  Clock::time_point last_progress{};
  for (;;) {
    for (const auto& o : pool_.poll()) handle(o);
    if (g_stop_requests != seen_stops) {
      seen_stops = g_stop_requests;
      if (!stopping_) {
        std::fprintf(stderr, "\nstopping: asking %zu worker(s) to checkpoint\n", pool_.size());
        stopping_ = true;
        pool_.signal_all(SIGTERM);
        kill_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(opt_.stop_grace_s));
      } else {
        kill_at = Clock::now();
      }
    }
    if (kill_at && Clock::now() >= *kill_at) pool_.signal_all(SIGKILL);
    launch_next();
    if (Clock::now() - last_progress > std::chrono::milliseconds(250)) {
      progress.show(progress_state());
      last_progress = Clock::now();
    }
    if (pool_.size() == 0 && (stopping_ || queue_.empty())) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto final_state = progress_state();
  progress.finish(final_state);
  if (stopping_) {
    std::fprintf(stderr, "stopped; continue with: amoeba resume --db %s\n", opt_.db.c_str());
    return kExitInterrupted;
  }
  std::fprintf(stderr, "%d finished, %d failed%s\n", final_state.done, final_state.failed,
               final_state.failed ? " (amoeba status --db ... lists the reasons)" : "");
  return kExitOk;
}

// Points simulated by another build are not silently mixed with ours.
bool engine_matches(Store& store, const std::string& ours, bool allowed) {
  bool same = true;
  for (const auto& [version, n] : store.finished_engine_versions()) {
    if (version == ours) continue;
    std::fprintf(stderr, "%s: %d finished point(s) were simulated by engine build '%s', this is '%s'%s\n",
                 allowed ? "note" : "refusing", n, version.c_str(), ours.c_str(),
                 allowed ? "" : "; pass --allow-engine-change to mix them");
    same = false;
  }
  return same || allowed;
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
    } catch (const BadInput& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return kExitBadInput;
    }
  } else if (!fs::exists(opt.db)) {
    std::fprintf(stderr, "no database '%s'\n", opt.db.c_str());
    return kExitBadInput;
  }
  // A mistyped --db folder is refused, not created (with all its parents).
  if (const fs::path folder = opt.db.parent_path(); !folder.empty() && !fs::is_directory(folder)) {
    std::fprintf(stderr, "--db: directory '%s' does not exist (create it first)\n",
                 folder.c_str());
    return kExitBadInput;
  }
  try {
    Store::check_file(opt.db);
    auto lock = Lock::try_acquire(Store::lock_path_for(opt.db));
    if (!lock) {
      std::string who = "another orchestrator";
      try {
        Store reader(opt.db, Database::Mode::ReadOnly);
        auto q = reader.db().prepare(
            "SELECT pid, host, command, started_at FROM orchestrator WHERE pid IS NOT NULL");
        if (q.step())
          who = "orchestrator pid " + q.text(0) + " on " + q.text(1) + " (" + q.text(2) +
                ", since " + q.text(3) + ")";
      } catch (const DbError&) {
      }
      std::fprintf(stderr, "refusing: %s is already working on %s\n", who.c_str(), opt.db.c_str());
      return kExitFailure;
    }
    Store store(opt.db, Database::Mode::ReadWrite);
    if (mode != Mode::Reclassify &&
        !engine_matches(store, engine_version(), opt.allow_engine_change))
      return kExitBadInput;
    const fs::path runs_dir = Store::runs_dir_for(opt.db);
    if (mode == Mode::Sweep) {
      store.save_sweep(*plan, fs::absolute(opt.sweep_file), doc, runs_dir);
      const auto points = plan->points();
      const int added = store.add_points(points, runs_dir);
      std::fprintf(stderr, "sweep '%s': %zu point(s), %d new\n", plan->name.c_str(),
                   points.size(), added);
    }
    fs::create_directories(runs_dir);
    StopSignals signals;
    store.claim_orchestrator(mode == Mode::Sweep    ? "sweep"
                             : mode == Mode::Resume ? "resume"
                                                    : "reclassify",
                             opt.workers, engine_version());
    Orchestrator orchestrator(mode, opt, store, store.limits());
    const int rc = orchestrator.run();
    store.release_orchestrator();
    return rc;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace amoeba::sweep
