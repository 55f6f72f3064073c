#pragma once
// Worker processes: each job is a separate OS process in its own process group, so a crash,
// abort or out-of-memory kill of one job cannot touch the orchestrator or the other jobs,
// and a whole job (with any children) can be signalled at once.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace amoeba::sweep {

struct Job {
  std::string key;                    // caller's name for the job (the point id)
  std::vector<std::string> argv;      // argv[0] is the executable path
  std::filesystem::path stdout_file;  // truncated
  std::filesystem::path stderr_file;  // appended
  double timeout_s;                   // wall seconds, then SIGKILL
  // A job in the caller's own group dies with it when the group is killed (a sweep task's
  // engine); one in its own group is isolated from it (a task of the orchestrator).
  bool own_group = true;
  // Address-space limit of the process (RLIMIT_AS, bytes); 0: none. An allocation beyond it
  // fails in the job (std::bad_alloc), which is how a job learns it asked for too much.
  std::uint64_t memory_bytes = 0;
};

// How a process ended.
struct ProcessEnd {
  bool ran = true;
  bool signaled = false;   // killed by a signal (code is its number)
  int code = 0;            // exit code or signal number
  bool timed_out = false;  // killed by the pool for exceeding its timeout
  double wall_s = 0;
  double cpu_s = 0;  // user + system CPU seconds of the job (unlike wall_s, blind to load)

  bool ok() const { return ran && !signaled && code == 0; }
  std::int64_t exit_code() const { return signaled ? -code : code; }  // negative: signal
  std::string describe() const;  // "exit code 3", "signal 11 (SIGSEGV)"
};

struct Outcome : ProcessEnd {
  std::string key;
};

class Pool {
 public:
  ~Pool();  // kills what is still running (only reached on error paths)

  pid_t start(const Job& job);  // throws std::system_error if fork fails
  // Reaps exited jobs and kills (SIGKILL) those past their timeout; returns the exited ones.
  std::vector<Outcome> poll();
  void signal_all(int sig);  // to every job (its process group if it has one)
  std::size_t size() const { return running_.size(); }

 private:
  struct Running {
    Job job;
    pid_t pid;
    std::chrono::steady_clock::time_point started;
    bool killed_for_timeout = false;
  };
  static void signal(const Running& r, int sig);
  std::vector<Running> running_;
};

// Processes left by an orchestrator that was killed: every `amoeba run|analyze|task` whose
// command line names `dir` or a path under it (the recorded worker pids among them; matching
// the command line keeps a recycled pid safe). Kills their groups (SIGKILL), waits until they
// are gone and returns how many there were.
int kill_leftovers(const std::filesystem::path& dir);
// The same for several folders in one look at the process table.
int kill_leftovers(const std::vector<std::filesystem::path>& dirs);

// This running executable (what a job re-runs as `amoeba run`).
std::filesystem::path self_executable();

// False once pid has exited (a zombie waiting for its reaper counts as exited).
bool process_alive(pid_t pid);

}  // namespace amoeba::sweep
