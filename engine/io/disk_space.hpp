#pragma once
// Whether a failed write met a full filesystem. HDF5 does not hand errno through its error
// stack, so the answer is read off the filesystem itself once the write has failed.
#include <cstdint>
#include <filesystem>
#include <optional>

namespace amoeba {

// Below this many free bytes a failed write is taken for a full disk: more than the largest
// single write of a run (a checkpoint of eight float64 fields at N = 512 is 16 MB).
inline constexpr std::uintmax_t kDiskFullBelowBytes = 32u << 20;

// The bytes still available to this process on the filesystem holding `path` (its nearest
// existing ancestor); nullopt when it cannot be asked.
std::optional<std::uintmax_t> available_bytes(const std::filesystem::path& path);

// A write under `path` just failed: was it for want of space?
bool disk_is_full(const std::filesystem::path& path);

}  // namespace amoeba
