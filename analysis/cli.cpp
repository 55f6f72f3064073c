// Subcommands of the analysis module.
#include "app/command.hpp"

namespace amoeba {

std::vector<Command> analysis_commands() { return {}; }

}  // namespace amoeba
