// `comoving`: keeps the cell in the middle of the periodic box. After a step, when the centre
// of mass of phi has drifted more than one cell from the box centre, every field is rolled by
// whole cells (an exact periodic shift: no interpolation, nothing lost) and the shift is added
// to state.origin, so origin + box position is the continuous trajectory.
#include <cmath>
#include <vector>

#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class Comoving final : public Effect {
 public:
  explicit Comoving(EffectContext& ctx) : work_(ctx.scene.grid) {}

  void attach(Schedule& schedule) override {
    schedule.after_step.push_back({[this](State& s) { recentre(s); }});
  }

  nlohmann::json stats() const override { return {{"shifts", shifts_}}; }

 private:
  void recentre(State& s) {
    const Grid& g = s.grid;
    double m = 0, mx = 0, my = 0;
    for (int iy = 0; iy < g.N; ++iy)
      for (int ix = 0; ix < g.N; ++ix) {
        const double p = s.phi.at(ix, iy);
        m += p;
        mx += p * g.x(ix);
        my += p * g.y(iy);
      }
    if (!(m > 0)) return;
    const double dx = (mx / m - 0.5 * g.L) / g.h, dy = (my / m - 0.5 * g.L) / g.h;
    if (std::abs(dx) <= 1 && std::abs(dy) <= 1) return;
    const int sx = static_cast<int>(std::lround(dx)), sy = static_cast<int>(std::lround(dy));
    roll(g, s.phi, sx, sy);
    for (Field& c : s.C) roll(g, c, sx, sy);
    if (s.has_velocity())
      for (Field* f : {&s.vx, &s.vy, &s.u_east, &s.v_north, &s.p}) roll(g, *f, sx, sy);
    s.origin[0] += sx * g.h;
    s.origin[1] += sy * g.h;
    s.phi_changed();
    ++shifts_;
  }

  // f(ix, iy) <- f(ix + sx, iy + sy), periodic.
  void roll(const Grid& g, Field& f, int sx, int sy) {
    const int N = g.N;
    auto wrap = [N](int i) { return ((i % N) + N) % N; };
    for (int iy = 0; iy < N; ++iy) {
      const int from = wrap(iy + sy);
      for (int ix = 0; ix < N; ++ix) work_.at(ix, iy) = f.at(wrap(ix + sx), from);
    }
    std::swap(f, work_);
  }

  Field work_;
  long shifts_ = 0;
};

using C = Capability;

[[maybe_unused]] const bool registered = register_effect({
    .name = "comoving",
    .rank = 30,
    .description = "keeps the cell in the middle of the box by whole-cell periodic shifts",
    .make = make_effect<Comoving>,
    .provides = {C::cell_centred},
});

}  // namespace

}  // namespace amoeba
