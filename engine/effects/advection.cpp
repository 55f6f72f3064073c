// `advection`: conservative, bounded transport of the four species by the flow,
// dC/dt += -div(v C), van Leer-limited upwind fluxes on faces (core/transport.hpp). Needs an
// effect that provides the velocity (flow or prescribed_flow).
#include "core/transport.hpp"
#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class Advection final : public Effect {
 public:
  explicit Advection(EffectContext& ctx) : advector_(ctx.scene.grid) {}

  void attach(Schedule& schedule) override {
    schedule.species_rhs.push_back({[this](State& s, SpeciesFields& rhs, double dt) {
      // All species in one sweep over the faces.
      const Field* q[kSpecies];
      Field* out[kSpecies];
      for (int k = 0; k < kSpecies; ++k) {
        q[k] = &s.C[k];
        out[k] = &rhs[k];
      }
      advector_.add_rhs(q, s.u_east, s.v_north, out, dt);
    }});
    schedule.stability.push_back({[](const State& s) {
      return DtLimit{advection_dt_limit(s.grid, s.u_east, s.v_north), "species CFL 1/2 on max |v|"};
    }});
  }

 private:
  Advector advector_;
};

using C = Capability;

[[maybe_unused]] const bool registered = register_effect({
    .name = "advection",
    .rank = 10,
    .description = "transport of the four species by the flow, -div(v C)",
    .make = make_effect<Advection>,
    .needs = {C::velocity},
});

}  // namespace

}  // namespace amoeba
