#pragma once
// A run file the analysis cannot use (missing datasets, too few samples, non-finite values):
// reported as one line and exit code kExitBadInput, never a crash.
#include <stdexcept>

namespace amoeba::analysis {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace amoeba::analysis
