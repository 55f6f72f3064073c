#include "sweep/process/pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>
#include <thread>

namespace amoeba::sweep {

namespace {
double cpu_seconds(const rusage& u) {
  auto sec = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return sec(u.ru_utime) + sec(u.ru_stime);
}
}  // namespace

std::filesystem::path self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("/proc/self/exe") : p;
}

std::string ProcessEnd::describe() const {
  if (!signaled) return "exit code " + std::to_string(code);
  const char* name = sigabbrev_np(code);
  return "signal " + std::to_string(code) + (name ? std::string(" (SIG") + name + ")" : "");
}

Pool::~Pool() {
  signal_all(SIGKILL);
  for (const auto& r : running_) waitpid(r.pid, nullptr, 0);
}

pid_t Pool::start(const Job& job) {
  std::vector<char*> argv;
  for (const auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    if (job.own_group) setpgid(0, 0);
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(job.stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(job.stderr_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (in < 0 || out < 0 || err < 0) _exit(127);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    if (job.memory_bytes > 0) {
      const auto bytes = static_cast<rlim_t>(job.memory_bytes);
      const rlimit limit{bytes, bytes};
      if (setrlimit(RLIMIT_AS, &limit) != 0) _exit(127);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  // Also from the parent, so the group exists before anyone signals it.
  if (job.own_group) setpgid(pid, pid);
  running_.push_back({job, pid, std::chrono::steady_clock::now(), false});
  return pid;
}

std::vector<Outcome> Pool::poll() {
  std::vector<Outcome> done;
  const auto now = std::chrono::steady_clock::now();
  for (auto it = running_.begin(); it != running_.end();) {
    const double wall = std::chrono::duration<double>(now - it->started).count();
    int status = 0;
    rusage usage{};
    const pid_t r = wait4(it->pid, &status, WNOHANG, &usage);
    if (r == it->pid) {
      Outcome o;
      o.signaled = WIFSIGNALED(status);
      o.code = o.signaled ? WTERMSIG(status) : WEXITSTATUS(status);
      o.timed_out = it->killed_for_timeout;
      o.wall_s = wall;
      o.cpu_s = cpu_seconds(usage);
      o.key = it->job.key;
      // Whatever the job left behind in its group goes with it.
      if (it->job.own_group) kill(-it->pid, SIGKILL);
      done.push_back(o);
      it = running_.erase(it);
      continue;
    }
    if (!it->killed_for_timeout && wall > it->job.timeout_s) {
      signal(*it, SIGKILL);
      it->killed_for_timeout = true;
    }
    ++it;
  }
  return done;
}

void Pool::signal(const Running& r, int sig) {
  kill(r.job.own_group ? -r.pid : r.pid, sig);
}

void Pool::signal_all(int sig) {
  for (const auto& r : running_) signal(r, sig);
}

namespace {

std::vector<std::string> cmdline_of(const std::filesystem::path& proc_dir) {
  std::ifstream in(proc_dir / "cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  std::size_t start = 0;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i] == '\0') {
      args.push_back(all.substr(start, i - start));
      start = i + 1;
    }
  return args;
}

bool is_worker_in(const std::vector<std::string>& args, const std::vector<std::string>& dirs) {
  if (args.size() < 3 || (args[1] != "run" && args[1] != "analyze" && args[1] != "task"))
    return false;
  for (std::size_t i = 2; i < args.size(); ++i)
    for (const auto& dir : dirs)
      if (args[i] == dir || args[i].rfind(dir + "/", 0) == 0) return true;
  return false;
}

}  // namespace

bool process_alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto paren = line.rfind(')');  // the command name may hold spaces and parentheses
  return paren != std::string::npos && paren + 2 < line.size() && line[paren + 2] != 'Z';
}

int kill_leftovers(const std::filesystem::path& dir) {
  return kill_leftovers(std::vector<std::filesystem::path>{dir});
}

int kill_leftovers(const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) return 0;
  const std::vector<std::string> prefixes(dirs.begin(), dirs.end());
  std::vector<pid_t> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    if (pid == getpid() || !is_worker_in(cmdline_of(entry.path()), prefixes)) continue;
    found.push_back(pid);
    kill(-pid, SIGKILL);  // workers lead their own group
    kill(pid, SIGKILL);
  }
  for (int i = 0; i < 500; ++i) {
    bool all_gone = true;
    for (pid_t p : found) all_gone = all_gone && !process_alive(p);
    if (all_gone) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return static_cast<int>(found.size());
}

}  // namespace amoeba::sweep
