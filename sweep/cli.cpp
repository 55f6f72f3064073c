// Subcommands of the sweep module.
#include "app/command.hpp"

namespace amoeba {

std::vector<Command> sweep_commands() { return {}; }

}  // namespace amoeba
