// `reactions`: the four mass-conserving terms of the paper. Every term moves mass between
// species, so s + a + c and in + c are conserved exactly:
//   G = s (1 - a/a_max) (k1 w_m + k11 a + k12 c),   F = k2 a in,   B = k3 c
//   R_s = B - G,  R_a = G - F,  R_c = F - B,  R_in = B - F.
// The basal term is localised to the cortex by the cortex weight w_m: taken literally k1 s would
// activate substrate throughout the cytoplasm, while the paper restricts reactions to where the
// cortex and bulk weights overlap (a and c vanish off the cortex by themselves).
#include <algorithm>
#include <cmath>

#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class ReactionKinetics final : public Effect {
 public:
  explicit ReactionKinetics(EffectContext& ctx) : rates_(ctx.scene.reactions) {}

  void attach(Schedule& schedule) override {
    schedule.species_rhs.push_back({"reactions", [this](State& s, SpeciesFields& rhs, double) {
                                      add_rhs(s, rhs);
                                    }});
    schedule.stability.push_back({"reactions", [this](const State& s) { return limit(s); }});
  }

 private:
  void add_rhs(const State& s, SpeciesFields& rhs) const {
    const Field& wm = s.geometry.weight_cortex();
    const Field &a = s.C[kA], &c = s.C[kC], &sub = s.C[kS], &in = s.C[kIn];
    const double inv_amax = 1.0 / rates_.a_max;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double G =
          sub[i] * (1.0 - a[i] * inv_amax) * (rates_.k1 * wm[i] + rates_.k11 * a[i] + rates_.k12 * c[i]);
      const double F = rates_.k2 * a[i] * in[i];
      const double B = rates_.k3 * c[i];
      rhs[kS][i] += B - G;
      rhs[kA][i] += G - F;
      rhs[kC][i] += F - B;
      rhs[kIn][i] += B - F;
    }
  }

  // Forward Euler keeps every species non-negative if dt times each per-unit loss rate is < 1.
  DtLimit limit(const State& s) const {
    const Field& wm = s.geometry.weight_cortex();
    const Field &a = s.C[kA], &c = s.C[kC], &in = s.C[kIn];
    double rate = std::max(rates_.k3, 1e-30);  // loss of c
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double activation = std::abs(1.0 - a[i] / rates_.a_max) *
                                (rates_.k1 * wm[i] + rates_.k11 * a[i] + rates_.k12 * c[i]);
      rate = std::max({rate, activation, rates_.k2 * in[i], rates_.k2 * a[i]});
    }
    return {1.0 / rate, "largest per-unit reaction rate " + std::to_string(rate) + " 1/s"};
  }

  const Reactions& rates_;
};

}  // namespace

std::unique_ptr<Effect> make_reactions(EffectContext& ctx) { return std::make_unique<ReactionKinetics>(ctx); }

}  // namespace amoeba
