// `drag`: the friction -beta v of the whole fluid (mechanics.beta). It is linear and diagonal in
// Fourier space, so instead of an explicit force (which would add the limit dt < 2 / beta and
// lag v by a step) the flow solver puts beta into its implicit symbol 1/dt + nu k^2 + beta:
// exact, unconditionally stable and free. This effect therefore joins no stage; it exists so a
// scene states drag by name, and it requires `flow`, which reads it.
#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class Drag final : public Effect {
 public:
  explicit Drag(EffectContext& ctx) : beta_(ctx.scene.mechanics.beta) {
    if (!ctx.scene.effects.contains("flow"))
      throw InputError(ctx.options.path() + ": drag acts in the flow solver; enable flow");
  }

  void attach(Schedule&) override {}

  nlohmann::json stats() const override { return {{"beta", beta_}, {"implicit", true}}; }

 private:
  double beta_;
};

}  // namespace

std::unique_ptr<Effect> make_drag(EffectContext& ctx) { return std::make_unique<Drag>(ctx); }

}  // namespace amoeba
