// `drag`: the friction -beta v of the whole fluid (mechanics.beta). It is linear and diagonal in
// Fourier space, so instead of an explicit force (which would add the limit dt < 2 / beta and
// lag v by a step) the flow solver puts beta into its implicit symbol 1/dt + nu k^2 + beta:
// exact, unconditionally stable and free. This effect therefore joins no stage: it provides the
// drag term (Couplings::drag_beta) to `flow`, which it needs (its registration below), and to the
// capillary stability limit of `tension`.
#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class Drag final : public Effect {
 public:
  explicit Drag(EffectContext& ctx) : beta_(ctx.scene.mechanics.beta) {
    ctx.couplings.drag_beta = beta_;
  }

  void attach(Schedule&) override {}

  nlohmann::json stats() const override { return {{"beta", beta_}, {"implicit", true}}; }

 private:
  double beta_;
};

using C = Capability;

[[maybe_unused]] const bool registered = register_effect({
    .name = "drag",
    .rank = 60,
    .description =
        "drag -beta v of the fluid (mechanics.beta), in the flow solver's implicit symbol",
    .make = make_effect<Drag>,
    .provides = {C::drag},
    .needs = {C::flow_solver},
});

}  // namespace

}  // namespace amoeba
