// `reinit`: restores the tanh profile that transport slowly degrades, by the conservative,
// interface-preserving reinitialisation of core/reinit.hpp. Options:
//   every: apply after every M-th step (default 10);
//   steps: pseudo-time steps per application (default 2);
//   dtau:  pseudo-time step in um (default 0.8 of the stable limit h^2 / (8 eps_ok)).
#include "core/reinit.hpp"
#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class Reinit final : public Effect {
 public:
  explicit Reinit(EffectContext& ctx) : reinit_(ctx.scene.grid, ctx.scene.eps) {
    const Reader& o = ctx.options;
    every_ = o.integer("every", 1, 1000000, 10);
    steps_ = o.integer("steps", 1, 1000, 2);
    dtau_ = o.positive("dtau", 0.8 * reinit_.max_dtau());
    if (dtau_ > reinit_.max_dtau())
      o.fail("dtau", "must be <= h^2 / (8 eps_ok) = " + std::to_string(reinit_.max_dtau()) +
                         " um (explicit stability of the pseudo-time step)");
  }

  void attach(Schedule& schedule) override {
    schedule.shape.push_back({"reinit", [this](State& s, double) {
                                if (s.step % every_ != 0) return;
                                reinit_.apply(s.phi, steps_, dtau_);
                                s.phi_changed();
                                ++applications_;
                              }});
  }

  nlohmann::json stats() const override { return {{"applications", applications_}}; }

 private:
  Reinitializer reinit_;
  int every_ = 10, steps_ = 2;
  double dtau_ = 0;
  long applications_ = 0;
};

}  // namespace

std::unique_ptr<Effect> make_reinit(EffectContext& ctx) { return std::make_unique<Reinit>(ctx); }

}  // namespace amoeba
