// `chemotaxis`: an external chemoattractant cue that biases basal activation. The reactions'
// basal rate k1 becomes k1 (1 + g d), with d the distance (um) from the box centre along the
// direction `angle` (radians from +x toward +y) and g the relative change of k1 per um.
// The cue is measured from the cell's centre: with `comoving` (which this effect needs) the cell
// stays within one grid cell of the box centre, so the cue is a fixed field, computed once, and
// k1 at the cell centre stays k1. That is a gradient of fixed steepness whose level the cell
// adapts to (Dictyostelium responds to relative, not absolute, concentration differences), and it
// keeps a long run up the gradient well-posed. Mass is still conserved exactly: the cue only
// scales a flux from substrate to activator, inside `reactions` (which reads it as a coupling).
#include <cmath>
#include <string>

#include "effects/effect.hpp"
#include "input/input_error.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class Chemotaxis final : public Effect {
 public:
  explicit Chemotaxis(EffectContext& ctx)
      : g_(ctx.options.read_number("g")),
        angle_(ctx.options.read_number("angle")),
        cue_(ctx.scene.grid) {
    const Grid& grid = ctx.scene.grid;
    // k1 (1 + g d) must stay positive in the whole box, whose corners are L / sqrt 2 away.
    const double reach = grid.L / std::sqrt(2.0);
    if (std::abs(g_) * reach >= 1)
      throw InputError("scene.effects.chemotaxis.g: |g| L / sqrt(2) must be below 1 (here " +
                       std::to_string(std::abs(g_) * reach) +
                       "); a steeper cue would make k1 negative in the box corners");
    const double ux = std::cos(angle_), uy = std::sin(angle_), c = 0.5 * grid.L;
    for (int iy = 0; iy < grid.N; ++iy)
      for (int ix = 0; ix < grid.N; ++ix)
        cue_.at(ix, iy) = 1 + g_ * ((grid.x(ix) - c) * ux + (grid.y(iy) - c) * uy);
    if (g_ != 0) ctx.couplings.activation_cue = &cue_;
  }

  // Everything happens inside `reactions`, through the published cue.
  void attach(Schedule&) override {}

 private:
  double g_, angle_;
  Field cue_;
};

using C = Capability;

void declare_options(Block& b) {
  b.number("g", "relative change of k1 per um up the cue").unit("1/um").fallback(0.0);
  b.number("angle", "direction of increasing cue, from +x toward +y").unit("rad").fallback(0.0);
}

[[maybe_unused]] const bool registered = register_effect({
    .name = "chemotaxis",
    .rank = 40,
    .description =
        "external cue: basal activation k1 scaled by 1 + g d along `angle` (needs comoving)",
    .declare = declare_options,
    .make = make_effect<Chemotaxis>,
    .provides = {C::activation_cue},
    .needs = {C::cell_centred},
});

}  // namespace

}  // namespace amoeba
