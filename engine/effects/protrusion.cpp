// `protrusion`: the outward push of actin polymerisation, kC a n delta, proportional to the
// activator (mechanics.kC). Joins no stage when kC = 0.
#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class Protrusion final : public Effect {
 public:
  explicit Protrusion(EffectContext& ctx) : kC_(ctx.scene.mechanics.kC) {}

  void attach(Schedule& schedule) override {
    if (kC_ == 0) return;
    schedule.normal_force.push_back({[this](State& s, NormalForce& f) {
      const double* __restrict a = s.C[kActivator].data();
      double* __restrict c = f.c.data();
      for (std::size_t i = 0; i < f.c.size(); ++i) c[i] += kC_ * a[i];
    }});
  }

 private:
  double kC_;
};

[[maybe_unused]] const bool registered = register_effect({
    .name = "protrusion",
    .rank = 120,
    .description = "protrusion kC a n delta (mechanics.kC)",
    .make = make_effect<Protrusion>,
});

}  // namespace

}  // namespace amoeba
