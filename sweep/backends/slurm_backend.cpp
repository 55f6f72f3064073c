#include "sweep/backends/slurm_backend.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "input/atomic_file.hpp"
#include "sweep/process/capture.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

namespace {

std::string job_name(const std::string& launch) {
  return "amoeba-" + launch;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// Single quotes for /bin/sh: the script is kept next to the manifest, for people to read.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

bool slurm_state_is_final(const std::string& state) {
  // Anything else (PENDING, RUNNING, REQUEUED, CONFIGURING, COMPLETING, SUSPENDED, ...) may
  // still write results.
  for (const char* s : {"COMPLETED", "CANCELLED", "FAILED", "TIMEOUT", "NODE_FAIL", "PREEMPTED",
                        "BOOT_FAIL", "DEADLINE", "OUT_OF_MEMORY", "SPECIAL_EXIT", "REVOKED"})
    if (state.rfind(s, 0) == 0) return true;
  return false;
}

std::optional<SlurmStates> slurm_states(const std::set<std::string>& launches) {
  SlurmStates states;
  if (launches.empty()) return states;
  std::string names;
  for (const auto& l : launches) names += (names.empty() ? "" : ",") + job_name(l);
  // -r: one line per array task, also for pending ones; --states=all: finished ones too, for
  // as long as slurmctld remembers them (MinJobAge).
  const Captured c =
      capture({"squeue", "-h", "-r", "--states=all", "--name=" + names, "-o", "%j|%K|%T"});
  if (!c.started || c.code != 0) return std::nullopt;
  std::istringstream in(c.out);
  for (std::string line; std::getline(in, line);) {
    const auto a = line.find('|'), b = line.rfind('|');
    if (a == std::string::npos || a == b || line.rfind("amoeba-", 0) != 0) continue;
    try {
      const int slot = std::stoi(line.substr(a + 1, b - a - 1));
      states[{line.substr(7, a - 7), slot}] = trimmed(line.substr(b + 1));
    } catch (const std::exception&) {
      // "N/A" for a job that is not an array: not ours.
    }
  }
  return states;
}

namespace {

std::set<std::string> launches_of(const std::vector<TaskRow>& tasks) {
  std::set<std::string> launches;
  for (const auto& t : tasks) launches.insert(t.launch);
  return launches;
}

std::vector<TaskRow> still_running(const std::vector<TaskRow>& tasks) {
  if (tasks.empty()) return {};
  const auto states = slurm_states(launches_of(tasks));
  if (!states)
    throw std::runtime_error(
        "slurm: squeue did not answer, so which tasks still run is unknown; try again");
  std::vector<TaskRow> live;
  for (const auto& t : tasks)
    if (const auto s = states->find({t.launch, t.slot});
        s != states->end() && !slurm_state_is_final(s->second))
      live.push_back(t);
  return live;
}

// "slurm: 6 point(s) in 1 job array(s), 2 RUNNING, 4 PENDING".
std::string status_line(const std::vector<TaskRow>& tasks) {
  if (tasks.empty()) return "";
  const auto launches = launches_of(tasks);
  const auto states = slurm_states(launches);
  std::string line = "slurm: " + std::to_string(tasks.size()) + " point(s) in " +
                     std::to_string(launches.size()) + " job array(s)";
  if (!states) return line + "; squeue did not answer\n";
  std::map<std::string, int> by_state;
  for (const auto& t : tasks) {
    const auto s = states->find({t.launch, t.slot});
    ++by_state[s == states->end() ? "GONE (amoeba collect gathers it)" : s->second];
  }
  for (const auto& [state, n] : by_state) line += ", " + std::to_string(n) + " " + state;
  return line + "\n";
}

}  // namespace

const BackendKind& slurm_kind() {
  static const BackendKind kind{.name = "slurm",
                                .tasks_outlive_orchestrator = true,
                                .handles_are_pids = false,
                                .still_running = still_running,
                                .status_line = status_line,
                                .make = [](const BackendConfig& c) -> std::unique_ptr<Backend> {
                                  return std::make_unique<SlurmBackend>(c.slurm, c.engine,
                                                                        c.runs_dir);
                                }};
  return kind;
}

SlurmBackend::SlurmBackend(SlurmOptions options, fs::path engine, fs::path runs_dir)
    : opt_(std::move(options)), engine_(std::move(engine)), runs_dir_(std::move(runs_dir)) {}

int SlurmBackend::slot(std::size_t position) const {
  return static_cast<int>(position / static_cast<std::size_t>(opt_.chunk));
}

std::vector<std::string> SlurmBackend::start(const std::string& launch,
                                             const std::vector<Launch>& launches) {
  if (launches.empty()) return {};
  const fs::path dir = runs_dir_ / "slurm" / launch;
  fs::create_directories(dir);
  std::string manifest;
  for (const auto& l : launches) manifest += l.run_dir.string() + "\n";
  write_atomically(dir / "points.txt", manifest, true);
  const int n_tasks = slot(launches.size() - 1) + 1;
  const std::string script =
      "#!/bin/sh\n"
      "# Array task $SLURM_ARRAY_TASK_ID runs its chunk of the points listed in points.txt.\n"
      "exec " +
      quoted(engine_.string()) + " task --manifest " + quoted((dir / "points.txt").string()) +
      " --chunk " + std::to_string(opt_.chunk) + " --index \"$SLURM_ARRAY_TASK_ID\"\n";
  write_atomically(dir / "task.sh", script, true);
  std::vector<std::string> argv = {
      "sbatch", "--parsable", "--job-name=" + job_name(launch),
      "--array=0-" + std::to_string(n_tasks - 1) +
          (opt_.array_max > 0 ? "%" + std::to_string(opt_.array_max) : ""),
      "--output=" + (dir / "task-%a.out").string(),
      // A task whose node fails runs again; it skips the points it already finished.
      "--requeue", "--ntasks=1", "--cpus-per-task=1"};
  if (!opt_.partition.empty()) argv.push_back("--partition=" + opt_.partition);
  if (!opt_.time.empty()) argv.push_back("--time=" + opt_.time);
  argv.push_back((dir / "task.sh").string());
  const Captured c = capture(argv);
  if (!c.started)
    throw std::runtime_error("slurm: cannot run sbatch (is Slurm's client installed?)");
  const std::string out = trimmed(c.out);
  if (c.code != 0 || out.empty())
    throw std::runtime_error("slurm: sbatch refused the job array: " +
                             trimmed(c.err.empty() ? c.out : c.err));
  const std::string job = out.substr(0, out.find(';'));  // "JOBID[;CLUSTER]"
  std::vector<std::string> handles;
  for (std::size_t i = 0; i < launches.size(); ++i) {
    tasks_[{launch, slot(i)}].push_back(launches[i].point);
    handles.push_back(job + "_" + std::to_string(slot(i)));
  }
  return handles;
}

void SlurmBackend::adopt(const std::vector<TaskRow>& live) {
  for (const auto& t : live) tasks_[{t.launch, t.slot}].push_back(t.point_id);
}

std::vector<std::string> SlurmBackend::ended() {
  const auto now = std::chrono::steady_clock::now();
  if (tasks_.empty() || now - last_query_ < std::chrono::seconds(2)) return {};
  last_query_ = now;
  std::set<std::string> launches;
  for (const auto& [key, points] : tasks_) launches.insert(key.first);
  const auto states = slurm_states(launches);
  if (!states) return {};  // slurmctld busy or restarting: ask again later
  std::vector<std::string> ended;
  for (auto it = tasks_.begin(); it != tasks_.end();) {
    const auto s = states->find(it->first);
    if (s != states->end() && !slurm_state_is_final(s->second)) {
      ++it;
      continue;
    }
    ended.insert(ended.end(), it->second.begin(), it->second.end());
    it = tasks_.erase(it);
  }
  return ended;
}

std::size_t SlurmBackend::in_flight() const {
  std::size_t n = 0;
  for (const auto& [key, points] : tasks_) n += points.size();
  return n;
}

}  // namespace amoeba::sweep
