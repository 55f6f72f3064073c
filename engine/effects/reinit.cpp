// `reinit`: restores the tanh profile that transport slowly degrades, by the conservative,
// interface-preserving reinitialisation of core/reinit.hpp. Options: reinit_options().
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
    every_ = o.read_integer("every");
    steps_ = o.read_integer("steps");
    dtau_ = o.read_number("dtau", 0.8 * reinit_.max_dtau());
    if (dtau_ > reinit_.max_dtau())
      o.fail("dtau", "must be <= h^2 / (8 eps_ok) = " + std::to_string(reinit_.max_dtau()) +
                         " um (explicit stability of the pseudo-time step)");
  }

  void attach(Schedule& schedule) override {
    schedule.shape.push_back({[this](State& s, double) {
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

void declare_options(Block& b) {
  b.integer("every", "reinitialise after every this many steps").range(1, 1000000).fallback(10);
  b.integer("steps", "pseudo-time steps per reinitialisation").range(1, 1000).fallback(2);
  b.number("dtau",
           "pseudo-time step; default 0.8 of its stable limit h^2 / (8 eps / 6), "
           "which it must not exceed")
      .unit("um")
      .positive();
}

[[maybe_unused]] const bool registered = register_effect({
    .name = "reinit",
    .rank = 140,
    .description = "restores the tanh profile of phi (conservative reinitialisation)",
    .declare = declare_options,
    .make = make_effect<Reinit>,
});

}  // namespace

}  // namespace amoeba
