#pragma once
// Shared by the harnesses: the loaders under test read files, so each input is written to one
// scratch file per process (in TMPDIR; point it at a RAM disk for speed) and opened there.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace amoeba::fuzz {

// Removed when the fuzzer exits normally (a crash keeps it, next to the reproducer).
struct ScratchDir {
  std::filesystem::path path;
  ScratchDir()
      : path(std::filesystem::temp_directory_path() /
             ("amoeba-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

inline std::filesystem::path scratch_dir() {
  static const ScratchDir dir;
  return dir.path;
}

inline std::string write_input(const std::uint8_t* data, std::size_t size, const char* name) {
  const auto path = scratch_dir() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

}  // namespace amoeba::fuzz
