#include "sweep/task/task.hpp"

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <thread>

#include "cli/command.hpp"
#include "input/atomic_file.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/process/pool.hpp"
#include "sweep/task/run_progress.hpp"
#include "sweep/task/task_result.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_task_stop(int) {
  g_stop = 1;
}

fs::path spec_path(const fs::path& dir) {
  return dir / "task.json";
}

TaskSpec read_spec(const fs::path& dir) {
  std::ifstream in(spec_path(dir));
  const json j = json::parse(in, nullptr, false);
  if (!j.is_object() || j.value("format", "") != "amoeba-task/1")
    throw InputError(dir.string() + ": not a prepared run directory (no task.json)");
  try {
    TaskSpec spec{j.at("point").get<std::string>(),
                  j.at("launch").get<std::string>(),
                  j.at("analysis_only").get<bool>(),
                  j.at("timeout_s").get<double>(),
                  j.at("engine").get<std::string>(),
                  std::nullopt,
                  0};
    if (j.contains("run_length") && !j["run_length"].is_null()) {
      spec.run_length = parse_run_length(j["run_length"], "task.run_length");
      spec.end = j.at("end").get<double>();
    }
    if (j.contains("memory_mb")) spec.memory_mb = j.at("memory_mb").get<int>();
    return spec;
  } catch (const json::exception&) {
    throw InputError(spec_path(dir).string() + ": not a task of this build");
  } catch (const InputError& e) {
    throw InputError(spec_path(dir).string() + ": " + e.what());
  }
}

std::uintmax_t size_or_zero(const fs::path& file) {
  std::error_code ec;
  const auto n = fs::file_size(file, ec);
  return ec ? 0 : n;
}

// What `file` got since `offset`: its first line, and its last `max_bytes`.
std::string text_since(const fs::path& file, std::uintmax_t offset, std::size_t max_bytes) {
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

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}
// A progress line ends in '\r', not '\n': either ends a line.
std::string last_line(const std::string& text) {
  const auto nl = text.find_last_of("\r\n");
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

// Runs a child in this task's process group (so whoever signals the task's group reaches the
// engine too), forwarding a stop request; returns how it ended.
ProcessEnd run_child(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err,
                     double timeout_s, int memory_mb) {
  Pool pool;
  Job job{"child", argv, out, err, timeout_s, false};
  job.memory_bytes = static_cast<std::uint64_t>(memory_mb) << 20;
  pool.start(job);
  bool forwarded = false;
  for (;;) {
    for (const auto& o : pool.poll()) return o;
    if (g_stop && !forwarded) {
      pool.signal_all(SIGTERM);  // the engine checkpoints and exits 4
      forwarded = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

fs::path looks_path(const fs::path& dir) {
  return dir / "looks.json";
}

// The looks of earlier attempts (a task killed between two pieces continues from them).
std::vector<analysis::Look> read_looks(const fs::path& dir) {
  std::vector<analysis::Look> looks;
  std::ifstream in(looks_path(dir));
  const json j = json::parse(in, nullptr, false);
  if (!j.is_array()) return looks;
  try {
    for (const auto& l : j) looks.push_back(analysis::look_from_json(l));
  } catch (const json::exception&) {
    looks.clear();  // damaged: the looks are made again from the run file, which is the truth
  }
  return looks;
}

json looks_json(const std::vector<analysis::Look>& looks) {
  json j = json::array();
  for (const auto& l : looks) j.push_back(analysis::to_json(l));
  return j;
}

// Runs the engine once: a new run, or DIR's from its checkpoint; to `until` if given.
void simulate(const fs::path& dir, const TaskSpec& spec, std::optional<double> until,
              TaskResult& r) {
  std::vector<std::string> argv = {spec.engine.string(), "run"};
  // `run --resume` needs the engine's own scene.json (and uses checkpoint.h5 if present).
  if (fs::exists(dir / "scene.json"))
    argv.insert(argv.end(), {"--resume", dir.string()});
  else
    argv.insert(argv.end(), {(dir / "input.json").string(), "--out", dir.string()});
  if (until) {
    char text[64];
    std::snprintf(text, sizeof text, "%.17g", *until);
    argv.insert(argv.end(), {"--until", text});
  }
  const fs::path log = dir / "log.txt";
  const auto offset = size_or_zero(log);
  const double wall_before = r.simulation.ran ? r.simulation.wall_s : 0;
  r.simulation = run_child(argv, dir / "run.stdout", log, spec.timeout_s, spec.memory_mb);
  r.simulation.wall_s += wall_before;  // the pieces of one attempt add up
  if (const auto after = read_run_progress(dir)) {
    r.sim_state = after->state;
    r.sim_reason = after->reason;
    r.sim_cause = after->cause;
    r.t_reached = after->t;
  }
  // An input error is the engine's first line; a full disk its last (after its progress).
  const std::string said = text_since(log, offset, 1 << 20);
  r.sim_message = r.simulation.ran && !r.simulation.signaled && r.simulation.code == kExitDiskFull
                      ? last_line(said)
                      : first_line(said);
  r.log_tail = said.size() > 2000 ? said.substr(said.size() - 2000) : said;
  r.stop_requested = g_stop != 0;
}

// `amoeba analyze` on the run file as it is now; true when it gave a JSON object.
bool analyse(const fs::path& dir, const TaskSpec& spec, TaskResult& r) {
  const fs::path log = dir / "analysis.log";
  fs::remove(log);
  r.analysis = run_child({spec.engine.string(), "analyze", (dir / "run.h5").string()},
                         dir / "analysis.json", log, spec.timeout_s, 0);
  r.stop_requested = g_stop != 0;
  std::ifstream in(dir / "analysis.json");
  r.analysis_output = json::parse(in, nullptr, false);
  if (r.analysis_output.is_discarded() || !r.analysis_output.is_object())
    r.analysis_output = nullptr;
  const std::string tail = text_since(log, 0, 2000);
  r.analysis_message = last_line(tail);
  r.log_tail = r.analysis.ok() ? "" : tail;
  return r.analysis.ok() && r.analysis_output.is_object();
}

// A run at rest (paused or finished, its files closed) at progress.t, or nullopt.
std::optional<double> at_rest(const fs::path& dir, TaskResult& r) {
  const auto p = read_run_progress(dir);
  if (!p || !(p->state == "paused" || p->state == "finished") || !fs::exists(dir / "run.h5"))
    return std::nullopt;
  r.sim_state = p->state;
  return p->t;
}

// With early stop: pieces up to each look time, a look after each, until judge() ends it.
// Whatever stops it half-way leaves a checkpoint and looks.json to continue from.
TaskResult run_in_pieces(const fs::path& dir, const TaskSpec& spec, TaskResult r) {
  const analysis::RunLengthPolicy& policy = *spec.run_length;
  r.in_pieces = true;
  std::vector<analysis::Look> looks = read_looks(dir);
  for (;;) {
    const std::optional<double> t = at_rest(dir, r);
    // Looks past where the run is are of a run that has since been restarted: dropped.
    while (t && !looks.empty() && looks.back().t > *t + analysis::kTimeSlack) looks.pop_back();
    double until = 0;
    if (!t) {
      // Not at rest (a new run, or one stopped mid-piece): on to the look time the looks so
      // far lead to, as an uninterrupted task would; a checkpoint already past it just
      // reports where it is.
      until = looks.empty() ? std::min(policy.check_interval, spec.end)
                            : analysis::judge(looks, policy, spec.end).next;
    } else {
      if (looks.empty() || looks.back().t < *t - analysis::kTimeSlack) {
        if (!analyse(dir, spec, r)) return r;  // failed or stopped: the policy decides
        try {
          // The class as of where the run rests (its last snapshot may be a little earlier,
          // when time.end is off the snapshot grid).
          analysis::Look look = analysis::look_of(r.analysis_output);
          look.t = *t;
          looks.push_back(look);
        } catch (const json::exception& e) {
          r.analysis_message = std::string("analysis output lacks a key: ") + e.what();
          r.analysis_output = nullptr;
          return r;
        }
        write_atomically(looks_path(dir), looks_json(looks).dump() + "\n", false);
      }
      r.looks = looks_json(looks);
      r.t_reached = *t;
      const analysis::Verdict v = analysis::judge(looks, policy, spec.end);
      if (!v.ended_by.empty()) {
        // The look at t made by an earlier attempt: its analysis is the result, made again.
        if (!r.analysis_output.is_object() && !analyse(dir, spec, r)) return r;
        r.ended_by = v.ended_by;
        return r;
      }
      until = v.next;
    }
    if (g_stop) return r;
    r.analysis = ProcessEnd{};
    r.analysis.ran = false;
    r.analysis_output = nullptr;
    simulate(dir, spec, until, r);
    if (!r.simulation.ok() || g_stop) return r;
  }
}

TaskResult run_one(const fs::path& dir, const TaskSpec& spec) {
  TaskResult r;
  r.point = spec.point;
  r.launch = spec.launch;
  r.simulation.ran = false;
  r.analysis.ran = false;
  if (!spec.analysis_only && spec.run_length) return run_in_pieces(dir, spec, r);
  if (!spec.analysis_only) {
    const auto progress = read_run_progress(dir);
    const bool simulated = progress && progress->state == "finished" && fs::exists(dir / "run.h5");
    if (!simulated) {
      simulate(dir, spec, std::nullopt, r);
      if (!r.simulation.ok() || g_stop) return r;
      r.log_tail.clear();
    } else {
      r.t_reached = progress->t;
    }
    r.ended_by = analysis::kEndedAtEnd;  // the whole run, whatever its analysis does
  }
  analyse(dir, spec, r);
  return r;
}

}  // namespace

void prepare_task(const fs::path& dir, const TaskSpec& spec, const json& scene, bool fresh) {
  fs::create_directories(dir);
  std::error_code ec;
  if (fresh)
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.path().filename() != "log.txt") fs::remove_all(entry.path(), ec);
  fs::remove(result_path(dir), ec);
  if (!spec.analysis_only) write_atomically(dir / "input.json", scene.dump(2) + "\n", false);
  json j = {{"format", "amoeba-task/1"},   {"point", spec.point},
            {"launch", spec.launch},       {"analysis_only", spec.analysis_only},
            {"timeout_s", spec.timeout_s}, {"engine", spec.engine.string()}};
  if (spec.run_length) {
    j["run_length"] = analysis::to_json(*spec.run_length);
    j["end"] = spec.end;
  }
  if (spec.memory_mb > 0) j["memory_mb"] = spec.memory_mb;
  write_atomically(spec_path(dir), j.dump(2) + "\n", false);
}

int run_tasks(const std::vector<fs::path>& dirs) {
  struct sigaction sa {};
  sa.sa_handler = on_task_stop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  for (const auto& dir : dirs) {
    if (g_stop) return kExitInterrupted;
    TaskSpec spec;
    try {
      spec = read_spec(dir);
    } catch (const InputError& e) {
      std::fprintf(stderr, "task: %s\n", e.what());
      return kExitBadInput;
    }
    if (const auto done = read_task_result(dir); done && done->launch == spec.launch) continue;
    write_task_result(dir, run_one(dir, spec));
  }
  return g_stop ? kExitInterrupted : kExitOk;
}

std::vector<fs::path> chunk_of(const fs::path& manifest, long index, long chunk) {
  std::ifstream in(manifest);
  if (!in) throw InputError("--manifest: cannot read '" + manifest.string() + "'");
  std::vector<fs::path> dirs;
  long line_no = 0;
  for (std::string line; std::getline(in, line); ++line_no)
    if (line_no / chunk == index && !line.empty()) dirs.emplace_back(line);
  return dirs;
}

}  // namespace amoeba::sweep
