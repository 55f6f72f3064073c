#pragma once
// A subcommand of the `amoeba` executable, and the exit codes every subcommand shares. Neutral
// ground below the rooms: each room that has commands lists its own in one function (declared
// in its own header: analysis/cli.hpp, sweep/cli/commands.hpp; the engine's in engine/app), and
// only the composition root (engine/app/main.cpp) gathers the lists.
#include <string>
#include <vector>

namespace amoeba {

struct Command {
  std::string name;
  std::string summary;
  int (*run)(int argc, char** argv);  // argv[0] is the subcommand name
};

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;      // unexpected error (I/O, bug)
inline constexpr int kExitBadInput = 2;     // invalid scene/sweep/arguments: nothing written
inline constexpr int kExitUnstable = 3;     // run stopped on a named instability
inline constexpr int kExitInterrupted = 4;  // SIGINT/SIGTERM: checkpoint written, resumable
// sweep, resume, reclassify, collect: the sweep ended with failed points (amoeba status lists
// them); a model stop (ill-posed) is an outcome, not a failure.
inline constexpr int kExitPointsFailed = 5;
// run: an allocation failed (the process's address-space limit, e.g. a sweep's
// limits.memory_mb, or the machine's memory): the same scene under the same limit fails again.
inline constexpr int kExitOutOfMemory = 6;
// run: a write failed on a filesystem with no space left; the last checkpoint is intact, so
// --resume continues once space is freed (a sweep stops and keeps the point's attempts).
inline constexpr int kExitDiskFull = 7;

}  // namespace amoeba
