// `fault`: makes the engine process fail on purpose at simulated time `at`, so that the sweep's
// handling of real crashes and hangs can be tested end to end: kind "segfault" (SIGSEGV),
// "abort" (SIGABRT), "hang" (stops making progress until killed) or "unstable" (a named
// numerical instability, exit 3). `max_N` limits it to grids of at most that many cells a side,
// so that a point fails at a coarse preset and not at a finer one (the sweep's retry finer).
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/simulation.hpp"

namespace amoeba {
namespace {

class Fault final : public Effect {
 public:
  explicit Fault(EffectContext& ctx)
      : kind_(ctx.options.read_choice("kind")),
        at_(ctx.options.read_number("at")),
        armed_(ctx.scene.grid.N <= ctx.options.read_integer("max_N")) {}

  void attach(Schedule& schedule) override {
    if (!armed_) return;
    schedule.after_step.push_back({[this](State& s) {
      if (s.t >= at_) trigger(s.t);
    }});
  }

 private:
  [[noreturn]] void trigger(double t) const {
    if (kind_ == "segfault") std::raise(SIGSEGV);
    if (kind_ == "abort") std::abort();
    if (kind_ == "unstable")
      throw Instability("fault", "forced numerical instability at t = " + std::to_string(t) + " s");
    while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
  }

  std::string kind_;
  double at_;
  bool armed_;
};

void declare_options(Block& b) {
  b.choice("kind", {"segfault", "abort", "hang", "unstable"}, "how the process fails")
      .fallback("segfault");
  b.number("at", "simulated time of the failure").unit("s").non_negative().fallback(0.0);
  b.integer("max_N", "fails only on grids of at most this many cells a side")
      .range(2, 1 << 20)
      .fallback(1 << 20);
}

[[maybe_unused]] const bool registered = register_effect({
    .name = "fault",
    .rank = 70,
    .description = "fails the engine process on purpose (tests of the sweep)",
    .declare = declare_options,
    .make = make_effect<Fault>,
});

}  // namespace

}  // namespace amoeba
