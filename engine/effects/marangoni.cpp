// `marangoni`: the tangential (Marangoni) force of the activator-dependent tension
// sigma = sigma0 + k_sigma a: grad_s sigma delta = k_sigma (grad a - n (n . grad a)) delta,
// which drives cortical flow from low to high tension. With k_sigma = 0 the term vanishes
// identically: the effect then joins no stage and never evaluates (stats: evaluations).
#include "core/operators.hpp"
#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class Marangoni final : public Effect {
 public:
  explicit Marangoni(EffectContext& ctx) : k_sigma_(ctx.scene.mechanics.k_sigma) {
    if (k_sigma_ != 0) {
      grad_ax_ = Field(ctx.scene.grid);
      grad_ay_ = Field(ctx.scene.grid);
    }
  }

  void attach(Schedule& schedule) override {
    if (k_sigma_ == 0) return;
    schedule.force.push_back({"marangoni", [this](State& s, Field& fx, Field& fy) {
                                add_force(s, fx, fy);
                              }});
  }

  nlohmann::json stats() const override { return {{"evaluations", evaluations_}}; }

 private:
  void add_force(const State& s, Field& fx, Field& fy) {
    gradient(s.grid, s.C[kA], grad_ax_, grad_ay_);
    const Field &nx = s.geometry.normal_x(), &ny = s.geometry.normal_y();
    const Field& delta = s.geometry.delta();
    for (std::size_t i = 0; i < fx.size(); ++i) {
      const double gx = grad_ax_[i], gy = grad_ay_[i];
      const double normal_part = nx[i] * gx + ny[i] * gy;
      const double c = k_sigma_ * delta[i];
      fx[i] += c * (gx - nx[i] * normal_part);
      fy[i] += c * (gy - ny[i] * normal_part);
    }
    ++evaluations_;
  }

  double k_sigma_;
  Field grad_ax_, grad_ay_;
  long evaluations_ = 0;
};

}  // namespace

std::unique_ptr<Effect> make_marangoni(EffectContext& ctx) {
  return std::make_unique<Marangoni>(ctx);
}

}  // namespace amoeba
