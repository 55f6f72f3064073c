#pragma once
// Moved to cli/command.hpp (the command interface every room's commands implement, beside the
// rooms, not in the composition root). Kept only for engine/scene/runner.cpp, which still names
// this path; remove once it includes cli/command.hpp.
#include "cli/command.hpp"
