#pragma once
// Checkpoints: the whole evolving state plus the output bookkeeping, so that a resumed run
// continues bit for bit. Written to a temporary file, synced and renamed: a checkpoint is
// always whole, even if the process dies while writing one. Sealed with its length and an
// FNV-1a checksum, checked before HDF5 reads it, so that a damaged file is refused by us.
#include <string>

#include "core/state.hpp"
#include "io/diagnostics.hpp"

namespace amoeba {

struct OutputProgress {
  long series_done = 0;  // samples taken; the next is at series_done * interval
  long snapshots_done = 0;
  long checkpoints_done = 0;
  DiagnosticsMemory memory;
  std::size_t series_rows = 0;  // rows on disk at the checkpoint
  std::size_t snapshot_rows = 0;
};

void write_checkpoint(const std::string& path, const State& s, const OutputProgress& progress);
// False if there is no checkpoint at `path`; throws h5::Error if it is unsealed, damaged,
// unreadable or does not fit (the state is then untouched).
bool read_checkpoint(const std::string& path, State& s, OutputProgress& progress);

}  // namespace amoeba
