// `area`: keeps the projected area near A0, -alpha (A - A0) n delta (mechanics.alpha, A0; A0 = 0
// means the initial area). A single global coefficient per step; no stage when alpha = 0.
// Its relaxation rate, about alpha times the perimeter over the flow resistance, is far below
// the capillary one, so it adds no stability limit of its own.
#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class Area final : public Effect {
 public:
  explicit Area(EffectContext& ctx)
      : alpha_(ctx.scene.mechanics.alpha),
        A0_(ctx.scene.mechanics.A0 > 0 ? ctx.scene.mechanics.A0 : ctx.state.geometry.area()) {}

  void attach(Schedule& schedule) override {
    if (alpha_ == 0) return;
    schedule.normal_force.push_back(
        {[this](State& s, NormalForce& f) { f.uniform += -alpha_ * (s.geometry.area() - A0_); }});
  }

  nlohmann::json stats() const override { return {{"A0", A0_}}; }

 private:
  double alpha_, A0_;
};

[[maybe_unused]] const bool registered = register_effect({
    .name = "area",
    .rank = 20,
    .description = "area constraint -alpha (A - A0) n delta (mechanics.alpha, A0)",
    .make = make_effect<Area>,
});

}  // namespace

}  // namespace amoeba
