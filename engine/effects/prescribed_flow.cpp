// `prescribed_flow`: a fixed, exactly divergence-free velocity, for transport tests before (or
// instead of) the flow solver. kind "rotation": solid-body rotation at angular velocity omega
// (rad/s, counter-clockwise) about `center` inside radius r_solid, tapering smoothly to rest at
// r_rest < L/2 so that the field is periodic. Face velocities are differences of a stream
// function at cell corners, so the discrete divergence vanishes to round-off.
#include <cmath>
#include <numbers>

#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class PrescribedFlow final : public Effect {
 public:
  explicit PrescribedFlow(EffectContext& ctx) {
    const Reader& o = ctx.options;
    const Grid& g = ctx.scene.grid;
    o.read_choice("kind");
    omega_ = o.read_number("omega");
    std::array<double, 2> center{0.5 * g.L, 0.5 * g.L};
    if (o.has("center")) {
      const auto c = o.numbers("center", 2);
      center = {c[0], c[1]};
    }
    r_solid_ = o.read_number("r_solid", 0.35 * g.L);
    r_rest_ = o.read_number("r_rest", 0.48 * g.L);
    if (r_rest_ <= r_solid_ || r_rest_ >= 0.5 * g.L)
      o.fail("r_rest", "must satisfy r_solid < r_rest < L/2");
    ctx.state.require_velocity();
    fill(ctx.state, center);
  }

  void attach(Schedule&) override {}  // the field is set once and never changes

 private:
  // Stream function psi(r) with u = d psi/dy, v = -d psi/dx: psi' = -omega r inside r_solid,
  // times a cos^2 taper to zero at r_rest; integrated by the midpoint rule on a fine radius grid.
  double psi(double r) const {
    const int n = 2000;
    const double dr = r / n;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double ri = (i + 0.5) * dr;
      double taper = 1.0;
      if (ri > r_rest_)
        taper = 0.0;
      else if (ri > r_solid_) {
        const double x = (ri - r_solid_) / (r_rest_ - r_solid_);
        taper = std::pow(std::cos(0.5 * std::numbers::pi * x), 2);
      }
      sum += -omega_ * ri * taper * dr;
    }
    return sum;
  }

  void fill(State& s, const std::array<double, 2>& center) const {
    const Grid& g = s.grid;
    const int N = g.N;
    // psi at the corner (ix h, iy h), minimum image about the centre.
    Field corner(g);
    for (int iy = 0; iy < N; ++iy)
      for (int ix = 0; ix < N; ++ix) {
        double dx = ix * g.h - center[0], dy = iy * g.h - center[1];
        dx -= g.L * std::round(dx / g.L);
        dy -= g.L * std::round(dy / g.L);
        corner.at(ix, iy) = psi(std::hypot(dx, dy));
      }
    for (int iy = 0; iy < N; ++iy)
      for (int ix = 0; ix < N; ++ix) {
        const int xe = g.wrap(ix + 1), yn = g.wrap(iy + 1);
        s.u_east.at(ix, iy) = (corner.at(xe, yn) - corner.at(xe, iy)) / g.h;
        s.v_north.at(ix, iy) = -(corner.at(xe, yn) - corner.at(ix, yn)) / g.h;
      }
    for (int iy = 0; iy < N; ++iy)
      for (int ix = 0; ix < N; ++ix) {
        s.vx.at(ix, iy) = 0.5 * (s.u_east.at(ix, iy) + s.u_east.at(g.wrap(ix - 1), iy));
        s.vy.at(ix, iy) = 0.5 * (s.v_north.at(ix, iy) + s.v_north.at(ix, g.wrap(iy - 1)));
      }
  }

  double omega_ = 0, r_solid_ = 0, r_rest_ = 0;
};

using C = Capability;

void declare_options(Block& b) {
  b.choice("kind", {"rotation"}, "solid-body rotation tapering to rest").fallback("rotation");
  b.number("omega", "angular velocity, counter-clockwise").unit("rad/s").required();
  b.numbers("center", 2, "centre of the rotation; default the box centre").unit("um");
  b.number("r_solid", "radius of solid-body rotation; default 0.35 L").unit("um").positive();
  b.number("r_rest",
           "radius beyond which the fluid is at rest; default 0.48 L; "
           "r_solid < r_rest < L/2")
      .unit("um")
      .positive();
}

[[maybe_unused]] const bool registered = register_effect({
    .name = "prescribed_flow",
    .rank = 110,
    .description = "a fixed divergence-free velocity (transport tests)",
    .declare = declare_options,
    .make = make_effect<PrescribedFlow>,
    .provides = {C::velocity},
});

}  // namespace

}  // namespace amoeba
