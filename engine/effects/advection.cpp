// `advection`: conservative, bounded transport of the four species by the flow,
// dC/dt += -div(v C), van Leer-limited upwind fluxes on faces (core/transport.hpp). Needs an
// effect that provides the velocity (flow or prescribed_flow).
#include "core/transport.hpp"
#include "effects/effect.hpp"
#include "scene/reader.hpp"

namespace amoeba {
namespace {

class Advection final : public Effect {
 public:
  explicit Advection(EffectContext& ctx) : state_(ctx.state) {}

  void attach(Schedule& schedule) override {
    if (!state_.has_velocity())
      throw InputError("scene.effects.advection: needs a velocity; enable flow or prescribed_flow");
    schedule.species_rhs.push_back({"advection", [](State& s, SpeciesFields& rhs, double dt) {
                                      for (int k = 0; k < kSpecies; ++k)
                                        add_advection_rhs(s.grid, s.C[k], s.u_east, s.v_north,
                                                          rhs[k], dt);
                                    }});
    schedule.stability.push_back({"advection", [](const State& s) {
                                    return DtLimit{advection_dt_limit(s.grid, s.u_east, s.v_north),
                                                   "species CFL 1/2 on max |v|"};
                                  }});
  }

 private:
  const State& state_;
};

}  // namespace

std::unique_ptr<Effect> make_advection(EffectContext& ctx) {
  return std::make_unique<Advection>(ctx);
}

}  // namespace amoeba
