#pragma once
// The analysis room's subcommands (analyze, classifier-check), for the composition root.
#include <vector>

#include "cli/command.hpp"

namespace amoeba {

std::vector<Command> analysis_commands();

}  // namespace amoeba
