#pragma once
// Files other processes read while they are being replaced (the progress file, checkpoints,
// sweep task results): written to a temporary name and renamed, so a reader sees the old
// content or the new, never a torn one.
#include <filesystem>
#include <string>

namespace amoeba {

// fsync of a file or folder by path; errors are ignored (durability is best effort).
void sync_path(const std::filesystem::path& path);

// Writes `text` to `path` through `path`.tmp and a rename. With `durable`, the data and the
// rename are synced to disk first, so it survives a crash of the machine too.
void write_atomically(const std::filesystem::path& path, const std::string& text, bool durable);

}  // namespace amoeba
