// `amoeba run`: one scene, end to end.
#include "app/command.hpp"

namespace amoeba {

std::vector<Command> engine_commands() { return {}; }

}  // namespace amoeba
