// `reactions`: the four mass-conserving reaction terms (core/reaction_kinetics.hpp).
// forward_euler integrator: they join species_rhs and limit dt by the largest per-unit loss rate.
// imex integrator: before the step they linearise the stiff losses of s and in into the
// species' sinks (rates lambda_s, lambda_in and the explicit gain B at the start of the step),
// which the implicit solve takes together with the cytosolic diffusion; after it they give a
// and c exactly the fluxes G and F that s and in lost, and B that c lost. The local error
// estimate dt/2 |R(y^{n+1}) - R(y^n)| (the first-order term of both Euler halves), relative to
// tolerance * (|C| + the box mean of the species' conserved pool), sets the next dt.
// With `chemotaxis` the basal rate k1 is scaled by its cue field in every term.
#include <algorithm>
#include <cmath>

#include "core/reaction_kinetics.hpp"
#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

class ReactionKinetics final : public Effect {
 public:
  explicit ReactionKinetics(EffectContext& ctx)
      : k_(ctx.scene.reactions),
        imex_(ctx.scene.time.integrator == TimePolicy::Integrator::imex),
        rtol_(ctx.scene.time.tolerance),
        cue_(ctx.couplings.activation_cue) {
    if (!imex_) return;
    State& s = ctx.state;
    for (int k : {kSubstrate, kInhibitor}) {
      s.sink[k].rate = Field(s.grid);
      s.sink[k].source = Field(s.grid);
      s.sink[k].flux = Field(s.grid);
    }
    G_explicit_ = Field(s.grid);
    G0_ = Field(s.grid);
    F0_ = Field(s.grid);
    // Error scales from the conserved pools (constant over the run, resumed or not).
    const double area = s.grid.L * s.grid.L;
    const double pool_asc =
        (integral(s.C[kActivator], s.grid) + integral(s.C[kComplex], s.grid) + integral(s.C[kSubstrate], s.grid)) / area;
    const double pool_inc = (integral(s.C[kInhibitor], s.grid) + integral(s.C[kComplex], s.grid)) / area;
    floor_[kActivator] = floor_[kComplex] = floor_[kSubstrate] = std::max(pool_asc, 1e-300);
    floor_[kInhibitor] = std::max(pool_inc, 1e-300);
  }

  void attach(Schedule& schedule) override {
    if (imex_) {
      schedule.species_linearise.push_back({[this](State& s) { linearise(s); }});
      schedule.species_close.push_back(
          {[this](State& s, double dt) { return close(s, dt); }});
      schedule.stability.push_back({[this](const State& s) { return imex_limit(s); }});
      return;
    }
    schedule.species_rhs.push_back({[this](State& s, SpeciesFields& rhs, double) {
                                      add_rhs(s, rhs);
                                    }});
    schedule.stability.push_back({[this](const State& s) { return limit(s); }});
  }

  nlohmann::json stats() const override {
    if (!imex_) return nlohmann::json::object();
    return {{"largest_error", largest_error_}};
  }

 private:
  // The weight of the basal term k1 w_m in cell i: the cortex weight, scaled by the external
  // cue where `chemotaxis` publishes one.
  double basal(const Field& wm, std::size_t i) const { return cue_ ? wm[i] * (*cue_)[i] : wm[i]; }

  void add_rhs(const State& s, SpeciesFields& rhs) const {
    const Field& wm = s.geometry.weight_cortex();
    const Field &a = s.C[kActivator], &c = s.C[kComplex], &sub = s.C[kSubstrate], &in = s.C[kInhibitor];
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto [G, F, B] = reaction_fluxes(k_, a[i], c[i], sub[i], in[i], basal(wm, i));
      rhs[kSubstrate][i] += B - G;
      rhs[kActivator][i] += G - F;
      rhs[kComplex][i] += F - B;
      rhs[kInhibitor][i] += B - F;
    }
  }

  DtLimit limit(const State& s) const {
    const Field& wm = s.geometry.weight_cortex();
    const Field &a = s.C[kActivator], &c = s.C[kComplex], &in = s.C[kInhibitor];
    double rate = 1e-30;
    for (std::size_t i = 0; i < a.size(); ++i)
      rate = std::max(rate, largest_loss_rate(k_, a[i], c[i], in[i], basal(wm, i)));
    return {1.0 / rate, "largest per-unit reaction rate " + std::to_string(rate) + " 1/s"};
  }

  // Under IMEX only the losses of a (k2 in) and c (k3) are explicit.
  DtLimit imex_limit(const State& s) const {
    const double rate = std::max({k_.k3, k_.k2 * s.C[kInhibitor].max(), 1e-30});
    return {1.0 / rate, "explicit losses of a and c, " + std::to_string(rate) + " 1/s"};
  }

  void linearise(State& s) {
    const Field& wm = s.geometry.weight_cortex();
    const Field &a = s.C[kActivator], &c = s.C[kComplex], &sub = s.C[kSubstrate], &in = s.C[kInhibitor];
    LinearSink &ls = s.sink[kSubstrate], &li = s.sink[kInhibitor];
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double lambda_s = substrate_loss_rate(k_, a[i], c[i], basal(wm, i));
      const double B = k_.k3 * c[i];
      // A gain of s (a > a_max) is not a sink: it stays explicit, positive as a source.
      const double g_explicit = std::min(lambda_s, 0.0) * sub[i];
      ls.rate[i] = std::max(lambda_s, 0.0);
      ls.source[i] = B - g_explicit;
      li.rate[i] = k_.k2 * a[i];
      li.source[i] = B;
      G_explicit_[i] = g_explicit;
      G0_[i] = lambda_s * sub[i];
      F0_[i] = li.rate[i] * in[i];
    }
    ls.solved = li.solved = false;
  }

  double close(State& s, double dt) {
    const Field& wm = s.geometry.weight_cortex();
    Field &a = s.C[kActivator], &c = s.C[kComplex];
    const Field &sub = s.C[kSubstrate], &in = s.C[kInhibitor];
    const LinearSink &ls = s.sink[kSubstrate], &li = s.sink[kInhibitor];
    const Field& B0 = li.source;
    double error = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double G = ls.flux[i] + G_explicit_[i], F = li.flux[i];
      a[i] += dt * (G - F);
      c[i] += dt * (F - B0[i]);
      const auto r = reaction_fluxes(k_, a[i], c[i], sub[i], in[i], basal(wm, i));
      const double dG = r.G - G0_[i], dF = r.F - F0_[i], dB = r.B - B0[i];
      const double e = std::max({std::abs(dG - dF) / (floor_[kActivator] + std::abs(a[i])),
                                 std::abs(dF - dB) / (floor_[kComplex] + std::abs(c[i])),
                                 std::abs(dB - dG) / (floor_[kSubstrate] + std::abs(sub[i])),
                                 std::abs(dB - dF) / (floor_[kInhibitor] + std::abs(in[i]))});
      error = std::max(error, e);
    }
    error *= 0.5 * dt / rtol_;
    largest_error_ = std::max(largest_error_, error);
    return error;
  }

  const Reactions& k_;
  bool imex_;
  double rtol_;
  const Field* cue_;  // null without chemotaxis
  std::array<double, kSpecies> floor_{};
  Field G_explicit_, G0_, F0_;  // per step: the explicit part of G, and G, F at the start
  double largest_error_ = 0;
};

using C = Capability;

[[maybe_unused]] const bool registered = register_effect({
    .name = "reactions",
    .rank = 130,
    .description = "the four mass-conserving reaction terms (reactions block)",
    .make = make_effect<ReactionKinetics>,
    .uses = {C::activation_cue},
});

}  // namespace

}  // namespace amoeba
