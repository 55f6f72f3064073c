#include "sweep/process/stop_signals.hpp"

namespace amoeba::sweep {

namespace {
volatile std::sig_atomic_t g_stop_requests = 0;
extern "C" void on_stop_signal(int) {
  g_stop_requests = g_stop_requests + 1;
}
}  // namespace

StopSignals::StopSignals() {
  g_stop_requests = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

int StopSignals::requests() {
  return g_stop_requests;
}

}  // namespace amoeba::sweep
