#include "io/disk_space.hpp"

#include <system_error>

namespace amoeba {

std::optional<std::uintmax_t> available_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(path, ec);
  if (ec) return std::nullopt;
  while (!std::filesystem::exists(p, ec) && p.has_parent_path() && p != p.parent_path())
    p = p.parent_path();
  const auto info = std::filesystem::space(p, ec);
  if (ec) return std::nullopt;
  return info.available;
}

bool disk_is_full(const std::filesystem::path& path) {
  const auto free = available_bytes(path);
  return free && *free < kDiskFullBelowBytes;
}

}  // namespace amoeba
