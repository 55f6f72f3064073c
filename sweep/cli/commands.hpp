#pragma once
// The sweep's subcommands: the sweep's command-line glue (argument parsing only), above every
// sweep room; only the composition root (engine/app/main.cpp) includes it.
#include <vector>

#include "cli/command.hpp"

namespace amoeba {

std::vector<Command> sweep_commands();  // commands.cpp: sweep, resume, status, query, plot, ...
std::vector<Command> study_commands();  // bench.cpp: bench accuracy (sweep/study)

}  // namespace amoeba
