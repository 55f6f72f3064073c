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
  explicit Marangoni(EffectContext& ctx) : k_sigma_(ctx.scene.mechanics.k_sigma) {}

  void attach(Schedule& schedule) override {
    if (k_sigma_ == 0) return;
    schedule.force.push_back({"marangoni", [this](State& s, Field& fx, Field& fy) {
                                add_force(s, fx, fy);
                              }});
  }

  nlohmann::json stats() const override { return {{"evaluations", evaluations_}}; }

 private:
  // One pass: grad a by central differences on the fly (row pointers), projected on the
  // tangent of the cached normal.
  void add_force(const State& s, Field& fx, Field& fy) {
    const Grid& g = s.grid;
    const std::size_t n = static_cast<std::size_t>(g.N);
    const double half_h = 0.5 / g.h;
    const Field& a = s.C[kA];
    const Field &nx = s.geometry.normal_x(), &ny = s.geometry.normal_y();
    const Field& delta = s.geometry.delta();
    for (int iy = 0; iy < g.N; ++iy) {
      const std::size_t row = n * iy;
      const double* __restrict ac = a.data() + row;
      const double* __restrict an = a.data() + n * g.wrap(iy + 1);
      const double* __restrict as = a.data() + n * g.wrap(iy - 1);
      const double* __restrict nxr = nx.data() + row;
      const double* __restrict nyr = ny.data() + row;
      const double* __restrict dr = delta.data() + row;
      double* __restrict ox = fx.data() + row;
      double* __restrict oy = fy.data() + row;
      for_each_in_row(g.N, [&](int ix, int xw, int xe) {
        const double gx = half_h * (ac[xe] - ac[xw]), gy = half_h * (an[ix] - as[ix]);
        const double normal_part = nxr[ix] * gx + nyr[ix] * gy;
        const double c = k_sigma_ * dr[ix];
        ox[ix] += c * (gx - nxr[ix] * normal_part);
        oy[ix] += c * (gy - nyr[ix] * normal_part);
      });
    }
    ++evaluations_;
  }

  double k_sigma_;
  long evaluations_ = 0;
};

}  // namespace

std::unique_ptr<Effect> make_marangoni(EffectContext& ctx) {
  return std::make_unique<Marangoni>(ctx);
}

}  // namespace amoeba
