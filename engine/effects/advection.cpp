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
    schedule.species_rhs.push_back({"advection", [this](State& s, SpeciesFields& rhs, double dt) {
                                      // All species in one sweep over the faces.
                                      const Field* q[kSpecies];
                                      Field* out[kSpecies];
                                      for (int k = 0; k < kSpecies; ++k) {
                                        q[k] = &s.C[k];
                                        out[k] = &rhs[k];
                                      }
                                      advector_.add_rhs(q, s.u_east, s.v_north, out, dt);
                                    }});
    schedule.stability.push_back({"advection", [](const State& s) {
                                    return DtLimit{advection_dt_limit(s.grid, s.u_east, s.v_north),
                                                   "species CFL 1/2 on max |v|"};
                                  }});
  }

 private:
  Advector advector_;
};

}  // namespace

std::shared_ptr<const Block> advection_options() {
  static const auto block = std::make_shared<const Block>("transport of the four species by the flow, -div(v C)");
  return block;
}

std::unique_ptr<Effect> make_advection(EffectContext& ctx) {
  return std::make_unique<Advection>(ctx);
}

}  // namespace amoeba
