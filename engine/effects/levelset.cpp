// `levelset`: transport of the cell, d phi/dt + div(v phi) = 0, in flux form with van
// Leer-limited upwind face values (core/transport.hpp): integral phi is conserved to round-off
// and, within the CFL limit it adds to `stability`, forward Euler keeps phi in [0, 1]. Needs an
// effect that provides the velocity (flow or prescribed_flow).
//
// The cell must stay a cell of its box: once phi > 1/2 reaches every column (or every row) of
// the grid, the cell is as long as the period along that axis and meets its own periodic image.
// Its flow and shape are then those of an endless band, not of a free cell, so the run stops by
// name (the box is too small for the cell: a fault of the scene, not of the numerics).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/transport.hpp"
#include "effects/effect.hpp"
#include "input/format.hpp"
#include "scene/reader.hpp"
#include "scene/simulation.hpp"

namespace amoeba {
namespace {

// phi leaving [0, 1] by more than this means the transport lost boundedness: stop the run.
constexpr double kBoundTolerance = 1e-3;

class LevelSet final : public Effect {
 public:
  explicit LevelSet(EffectContext& ctx)
      : rhs_(ctx.scene.grid),
        advector_(ctx.scene.grid),
        column_(static_cast<std::size_t>(ctx.scene.grid.N)) {}

  void attach(Schedule& schedule) override {
    schedule.stability.push_back({[](const State& s) {
      return DtLimit{advection_dt_limit(s.grid, s.u_east, s.v_north), "phi CFL 1/2 on max |v|"};
    }});
    schedule.shape.push_back({[this](State& s, double dt) { advance(s, dt); }});
  }

 private:
  void advance(State& s, double dt) {
    rhs_.fill(0.0);
    // dt given: the Courant-corrected (Lax-Wendroff-limited) flux, second order in time too.
    const Field* q[] = {&s.phi};
    Field* out[] = {&rhs_};
    advector_.add_rhs(q, s.u_east, s.v_north, out, dt);
    double* __restrict phi = s.phi.data();
    const double* __restrict rhs = rhs_.data();
    for (std::size_t i = 0; i < rhs_.size(); ++i) phi[i] += dt * rhs[i];
    const FieldRange r = scan(s.phi);  // a NaN is left to the health check, as before
    const double lo = std::min(0.0, r.lo), hi = std::max(1.0, r.hi);
    s.phi_changed();
    check_fits_box(s);
    if (!(lo > -kBoundTolerance && hi < 1 + kBoundTolerance))
      throw Instability("levelset", "phi left [0, 1] (min " + std::to_string(lo) + ", max " +
                                        std::to_string(hi) + ") at t = " + std::to_string(s.t) +
                                        " s: the step exceeded a stability limit of the moving"
                                        " interface (transport CFL or capillary)");
  }

  void check_fits_box(const State& s) {
    const std::size_t n = static_cast<std::size_t>(s.grid.N);
    std::fill(column_.begin(), column_.end(), 0);
    std::size_t rows = 0;
    for (std::size_t iy = 0; iy < n; ++iy) {
      const double* __restrict phi = s.phi.data() + n * iy;
      unsigned char* __restrict col = column_.data();
      unsigned char row = 0;
      for (std::size_t ix = 0; ix < n; ++ix) {
        const unsigned char inside = phi[ix] > 0.5;
        col[ix] |= inside;
        row |= inside;
      }
      rows += row;
    }
    const std::size_t columns =
        static_cast<std::size_t>(std::count(column_.begin(), column_.end(), 1));
    if (columns < n && rows < n) return;
    throw Instability("levelset",
                      std::string("the cell spans the periodic box along ") +
                          (columns == n ? "x" : "y") + " at t = " + format_number(s.t, 6) +
                          " s (phi > 1/2 in every " + (columns == n ? "column" : "row") +
                          "): it meets its own image, so the box (domain.L = " +
                          format_number(s.grid.L, 6) + " um) is too small for this cell",
                      StopCause::model);
  }

  Field rhs_;
  Advector advector_;
  std::vector<unsigned char> column_;  // columns (x) holding phi > 1/2 in some row
};

using C = Capability;

[[maybe_unused]] const bool registered = register_effect({
    .name = "levelset",
    .rank = 90,
    .description = "transport of phi by the flow, d phi/dt + div(v phi) = 0",
    .make = make_effect<LevelSet>,
    .needs = {C::velocity},
});

}  // namespace

}  // namespace amoeba
