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

// f += k_sigma delta (grad a - n (n . grad a)) in one cell.
inline void marangoni_cell(std::size_t ix, std::size_t xw, std::size_t xe, double half_h,
                           double k_sigma, const double* __restrict ac, const double* __restrict an,
                           const double* __restrict as, const double* __restrict nx,
                           const double* __restrict ny, const double* __restrict delta,
                           double* __restrict fx, double* __restrict fy) {
  const double gx = half_h * (ac[xe] - ac[xw]), gy = half_h * (an[ix] - as[ix]);
  const double normal_part = nx[ix] * gx + ny[ix] * gy;
  const double c = k_sigma * delta[ix];
  fx[ix] += c * (gx - nx[ix] * normal_part);
  fy[ix] += c * (gy - ny[ix] * normal_part);
}

// One row, end columns wrapped; a real (not inlined) function so that restrict holds and the
// interior loop vectorises.
[[gnu::noinline]] void marangoni_row(std::size_t n, double half_h, double k_sigma,
                                     const double* __restrict ac, const double* __restrict an,
                                     const double* __restrict as, const double* __restrict nx,
                                     const double* __restrict ny, const double* __restrict delta,
                                     double* __restrict fx, double* __restrict fy) {
  auto cell = [&](std::size_t ix, std::size_t xw, std::size_t xe) {
    marangoni_cell(ix, xw, xe, half_h, k_sigma, ac, an, as, nx, ny, delta, fx, fy);
  };
  if (n == 1) return cell(0, 0, 0);
  cell(0, n - 1, 1);
  for (std::size_t ix = 1; ix + 1 < n; ++ix) cell(ix, ix - 1, ix + 1);
  cell(n - 1, n - 2, 0);
}

class Marangoni final : public Effect {
 public:
  explicit Marangoni(EffectContext& ctx) : k_sigma_(ctx.scene.mechanics.k_sigma) {}

  void attach(Schedule& schedule) override {
    if (k_sigma_ == 0) return;
    schedule.force.push_back({[this](State& s, Field& fx, Field& fy) { add_force(s, fx, fy); }});
  }

  nlohmann::json stats() const override { return {{"evaluations", evaluations_}}; }

 private:
  // One pass: grad a by central differences on the fly (row pointers), projected on the
  // tangent of the cached normal.
  void add_force(const State& s, Field& fx, Field& fy) {
    const Grid& g = s.grid;
    const std::size_t n = static_cast<std::size_t>(g.N);
    const Field& a = s.C[kActivator];
    const Field &nx = s.geometry.normal_x(), &ny = s.geometry.normal_y();
    const Field& delta = s.geometry.delta();
    for (int iy = 0; iy < g.N; ++iy) {
      const std::size_t row = n * iy;
      marangoni_row(n, 0.5 / g.h, k_sigma_, a.data() + row, a.data() + n * g.wrap(iy + 1),
                    a.data() + n * g.wrap(iy - 1), nx.data() + row, ny.data() + row,
                    delta.data() + row, fx.data() + row, fy.data() + row);
    }
    ++evaluations_;
  }

  double k_sigma_;
  long evaluations_ = 0;
};

[[maybe_unused]] const bool registered = register_effect({
    .name = "marangoni",
    .rank = 100,
    .description = "Marangoni force k_sigma grad_s a delta (mechanics.k_sigma)",
    .make = make_effect<Marangoni>,
});

}  // namespace

}  // namespace amoeba
