#include "scene/data_dirs.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace amoeba {
namespace {

namespace fs = std::filesystem;

fs::path data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path bin = exe.parent_path();
  // The build tree keeps its executables at its top level and in tests/ below it.
  for (const fs::path& candidate :
       {bin / "share" / "amoeba", bin.parent_path() / "share" / "amoeba"})
    if (fs::is_directory(candidate, ec)) return candidate;
  return bin.parent_path() / "share" / "amoeba";  // where an install puts it: named in messages
}

}  // namespace

std::string profiles_dir() {
  if (const char* env = std::getenv("AMOEBA_PROFILES"); env && *env) return env;
  return (data_dir() / "profiles").string();
}

std::string scenes_dir() {
  return (data_dir() / "scenes").string();
}

}  // namespace amoeba
