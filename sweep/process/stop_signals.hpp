#pragma once
// SIGINT/SIGTERM counted instead of killing the process, for the lifetime of a StopSignals: the
// loops that own worker processes (the orchestrator, the accuracy study) stop them themselves.
#include <csignal>

namespace amoeba::sweep {

class StopSignals {
 public:
  StopSignals();   // installs the handlers and resets the count
  ~StopSignals();  // restores the previous handlers
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // Stop requests received since construction.
  static int requests();

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace amoeba::sweep
