#pragma once
// Input the program cannot use (a scene, a sweep file, a run file, an argument): reported as one
// line naming the key and the rule, exit code 2 (cli/command.hpp), never a crash. what() is kept
// to one printable line, since keys and values come from outside.
#include <stdexcept>
#include <string>

namespace amoeba {

struct InputError : std::runtime_error {
  explicit InputError(const std::string& message);
};

}  // namespace amoeba
