// `tension`: the capillary force sigma kappa n_c delta, with n_c the normal toward the centre
// of curvature. The paper writes sigma kappa n with n outward and kappa = div n > 0 on a
// circle, which taken literally pushes a circle outward and amplifies every bump; the
// physical (Brackbill CSF) force points inward, f = -sigma kappa n delta = sigma kappa grad phi,
// and tests/engine/moving_cell_test.cpp proves a perturbed circle relaxes with it.
// sigma = sigma0 + k_sigma a when k_sigma != 0 (mechanics), else the constant sigma0.
//
// Stability (added to `stability`): the shape moves with a velocity computed from the force at
// the start of the step, so capillary relaxation is explicit. A bump of wave number k relaxes
// at rate gamma = sigma k^2 G(k) with G(k) = (1/2pi) int dq k^2 / ((k^2 + q^2)(nu (k^2 + q^2)
// + beta)) <= min(1 / (4 nu k), k / (2 beta)) (sigma per unit density, as all forces here);
// forward Euler needs dt gamma <= 2 at the largest grid wave number k = sqrt(2) pi / h. For
// nu > 0 this is dt <= 8 nu h / (sqrt(2) pi sigma). The transient model also carries inertia:
// an inviscid capillary wave needs Brackbill's dt < sqrt(h^3 / (2 pi sigma)); with implicit
// viscosity the larger of the two bounds holds (Galusinski & Vigneaux 2008). Inertia and drag
// are the flow's (Couplings, published by `flow` and `drag` before this effect is built).
// A negative sigma anywhere is an ill-posed (anti-diffusive) interface: the run stops.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"
#include "scene/simulation.hpp"

namespace amoeba {
namespace {

class Tension final : public Effect {
 public:
  explicit Tension(EffectContext& ctx)
      : mech_(ctx.scene.mechanics),
        transient_(ctx.couplings.flow_inertia),
        beta_(ctx.couplings.drag_beta) {}

  void attach(Schedule& schedule) override {
    if (mech_.sigma0 == 0 && mech_.k_sigma == 0) return;
    schedule.stability.push_back({[this](const State& s) { return limit(s); }});
    schedule.normal_force.push_back({[this](State& s, NormalForce& f) {
      const double* __restrict kappa = s.geometry.kappa().data();
      const double* __restrict a = s.C[kActivator].data();
      double* __restrict c = f.c.data();
      const double sigma0 = mech_.sigma0, k_sigma = mech_.k_sigma;
      for (std::size_t i = 0; i < f.c.size(); ++i) c[i] += -(sigma0 + k_sigma * a[i]) * kappa[i];
    }});
  }

 private:
  DtLimit limit(const State& s) const {
    const double a_max = s.C[kActivator].max();  // one pass, not two
    const double sigma_lo = mech_.sigma0 + std::min(0.0, mech_.k_sigma) * a_max;
    const double sigma_hi = mech_.sigma0 + std::max(0.0, mech_.k_sigma) * a_max;
    if (sigma_lo < 0)
      throw Instability("tension",
                        "sigma = sigma0 + k_sigma a reaches " + std::to_string(sigma_lo) +
                            " < 0 at t = " + std::to_string(s.t) + " s: negative cortical tension",
                        StopCause::model);
    const double h = s.grid.h, k = std::numbers::sqrt2 * std::numbers::pi / h;
    const double inf = std::numeric_limits<double>::infinity();
    const double G =
        std::min(mech_.nu > 0 ? 1.0 / (4 * mech_.nu * k) : inf, beta_ > 0 ? k / (2 * beta_) : inf);
    double dt = 2.0 / (sigma_hi * k * k * G);
    if (transient_) dt = std::max(dt, std::sqrt(h * h * h / (2 * std::numbers::pi * sigma_hi)));
    return {dt, "explicit capillary relaxation at the grid scale"};
  }

  Mechanics mech_;
  bool transient_;
  double beta_;
};

using C = Capability;

[[maybe_unused]] const bool registered = register_effect({
    .name = "tension",
    .rank = 150,
    .description = "capillary force -sigma kappa n delta, sigma = sigma0 + k_sigma a",
    .make = make_effect<Tension>,
    .uses = {C::flow_solver, C::drag},
});

}  // namespace

}  // namespace amoeba
