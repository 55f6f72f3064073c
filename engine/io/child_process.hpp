#pragma once
// Asking a child process: HDF5 can crash (not fail) on a file that a lost write damaged, so
// what must not take the engine down with it is first tried in a fork.
#include <functional>

namespace amoeba {

// Runs `use` in a forked child; true if it returned (an exception, a signal or any other exit
// is false). True without asking if the fork itself fails (the caller then tries for itself).
bool succeeds_in_a_child(const std::function<void()>& use);

}  // namespace amoeba
