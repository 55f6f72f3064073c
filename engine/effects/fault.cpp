// `fault`: makes the engine process fail on purpose at simulated time `at`, so that the sweep's
// handling of real crashes and hangs can be tested end to end: kind "segfault" (SIGSEGV),
// "abort" (SIGABRT) or "hang" (stops making progress until killed).
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <thread>

#include "effects/effect.hpp"
#include "scene/reader.hpp"

namespace amoeba {
namespace {

class Fault final : public Effect {
 public:
  explicit Fault(EffectContext& ctx)
      : kind_(ctx.options.read_choice("kind")), at_(ctx.options.read_number("at")) {}

  void attach(Schedule& schedule) override {
    schedule.after_step.push_back({"fault", [this](State& s) {
                                     if (s.t >= at_) trigger();
                                   }});
  }

 private:
  [[noreturn]] void trigger() const {
    if (kind_ == "segfault") std::raise(SIGSEGV);
    if (kind_ == "abort") std::abort();
    while (true) std::this_thread::sleep_for(std::chrono::seconds(1));
  }

  std::string kind_;
  double at_;
};

}  // namespace

std::shared_ptr<const Block> fault_options() {
  static const auto block = [] {
    auto b = std::make_shared<Block>("fails the engine process on purpose (tests of the sweep)");
    b->choice("kind", {"segfault", "abort", "hang"}, "how the process fails").fallback("segfault");
    b->number("at", "simulated time of the failure").unit("s").non_negative().fallback(0.0);
    return std::shared_ptr<const Block>(b);
  }();
  return block;
}

std::unique_ptr<Effect> make_fault(EffectContext& ctx) { return std::make_unique<Fault>(ctx); }

}  // namespace amoeba
