#include "io/child_process.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

namespace amoeba {

bool succeeds_in_a_child(const std::function<void()>& use) {
  std::fflush(nullptr);  // no buffered output is written twice
  const pid_t pid = fork();
  if (pid < 0) return true;
  if (pid == 0) {
    int code = 0;
    try {
      use();
    } catch (...) {
      code = 1;
    }
    _exit(code);  // no destructors or atexit handlers of the parent's objects
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace amoeba
