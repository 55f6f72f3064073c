#pragma once
// One orchestrator per database: an exclusive flock on DB.lock, released by the kernel when
// its holder dies, so a SIGKILLed orchestrator never leaves a stale lock behind.
#include <filesystem>
#include <optional>

namespace amoeba::sweep {

class Lock {
 public:
  // Empty if another process holds the lock.
  static std::optional<Lock> try_acquire(const std::filesystem::path& file);
  Lock(Lock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  Lock(const Lock&) = delete;
  Lock& operator=(const Lock&) = delete;
  Lock& operator=(Lock&&) = delete;
  ~Lock();

 private:
  explicit Lock(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace amoeba::sweep
