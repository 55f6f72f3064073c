#pragma once
// What a subcommand does with the errors of its work, written once: an error in the user's input
// (InputError, and the other types a command names as such) is one line on stderr and exit 2;
// any other exception is one line naming the command and exit 1.
#include <cstdio>
#include <exception>
#include <string>

#include "cli/command.hpp"
#include "input/input_error.hpp"
#include "input/one_line.hpp"

namespace amoeba {
namespace guarded_detail {

template <typename Fn>
int as_bad_input(const std::string&, Fn& fn) {
  return fn();
}

template <typename First, typename... Rest, typename Fn>
int as_bad_input(const std::string& prefix, Fn& fn) {
  try {
    return as_bad_input<Rest...>(prefix, fn);
  } catch (const First& e) {
    std::fprintf(stderr, "%s%s\n", prefix.c_str(), one_line(e.what()).c_str());
    return kExitBadInput;
  }
}

}  // namespace guarded_detail

// Runs fn (returning an exit code). `input_prefix` begins a bad-input message (an InputError
// already says "KEY.PATH: RULE"; a command may add the file it read); `what` begins any other.
template <typename... AlsoBadInput, typename Fn>
int guarded(const std::string& what, Fn&& fn, const std::string& input_prefix = "") {
  try {
    return guarded_detail::as_bad_input<InputError, AlsoBadInput...>(input_prefix, fn);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", what.c_str(), one_line(e.what()).c_str());
    return kExitFailure;
  }
}

}  // namespace amoeba
