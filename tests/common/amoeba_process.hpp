#pragma once
// The one way tests run the real `amoeba` binary: fork and exec with an argument vector (no
// shell, so paths need no quoting), in its own process group, stdout and stderr captured apart.
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

namespace amoeba::testing {

struct ProcessOptions {
  std::string binary = AMOEBA_BINARY;
  std::filesystem::path cwd;  // empty: the test's own
  double timeout_s = 600;     // then the process group is killed (a hung binary fails the test)
};

struct AmoebaResult {
  bool signaled = false;
  int exit_code = -1;  // 128 + signal when signaled
  std::string out, err;
  std::string output;  // err then out, for messages and searches in either
};

// Starts ARGV (the program's path first) in the background, in its own process group, with
// stdout and stderr sent to the given files (/dev/null when empty); the caller waits with
// wait_exit().
inline pid_t spawn_command(const std::vector<std::string>& argv_in,
                           const std::filesystem::path& cwd, const std::string& out_path = "",
                           const std::string& err_path = "") {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    const int out = ::open(out_path.empty() ? "/dev/null" : out_path.c_str(),
                           O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.empty() ? "/dev/null" : err_path.c_str(),
                           O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::dup2(in, 0);
    std::vector<char*> argv;
    for (const auto& a : argv_in) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also from here, so the group exists before anyone signals it
  return pid;
}

// Starts `binary ARGS...` in the background (see spawn_command).
inline pid_t spawn_amoeba(const std::vector<std::string>& args, const ProcessOptions& o = {},
                          const std::string& out_path = "", const std::string& err_path = "") {
  std::vector<std::string> argv{o.binary};
  argv.insert(argv.end(), args.begin(), args.end());
  return spawn_command(argv, o.cwd, out_path, err_path);
}

// Waits for a spawned process; its exit code, or 128 + the signal that ended it.
inline int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Runs ARGV (the program's path first) to completion, or until o.timeout_s, when its process
// group is killed; whatever it leaves behind in its group is killed with it. o.binary is not used.
inline AmoebaResult run_command(const std::vector<std::string>& argv,
                                const ProcessOptions& o = {}) {
  std::string templ = (std::filesystem::temp_directory_path() / "amoeba-cmd-XXXXXX").string();
  const std::filesystem::path scratch = ::mkdtemp(templ.data());
  const auto out_path = (scratch / "stdout").string(), err_path = (scratch / "stderr").string();
  const pid_t pid = spawn_command(argv, o.cwd, out_path, err_path);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(o.timeout_s));
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(-pid, SIGKILL);
  AmoebaResult r;
  r.signaled = WIFSIGNALED(status);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  r.output = r.err + r.out;
  std::error_code ec;
  std::filesystem::remove_all(scratch, ec);
  return r;
}

// Runs `binary ARGS...` to completion.
inline AmoebaResult run_amoeba(const std::vector<std::string>& args, const ProcessOptions& o = {}) {
  std::vector<std::string> argv{o.binary};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_command(argv, o);
}

}  // namespace amoeba::testing
