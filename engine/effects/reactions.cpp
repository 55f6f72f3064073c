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

// The per-cell loops of the IMEX kinetics as real functions of plain arrays: restrict pointer
// parameters (restrict locals copied from a struct do not vectorise), the rate constants by
// value and the cue chosen outside the loop, so that nothing the loop stores can alias what it
// reads and the loops vectorise. The arithmetic is that of the scalar code.
// The weight of the basal term k1 w_m: the cortex weight, scaled by the external cue where
// `chemotaxis` publishes one.
template <bool kCue>
inline double basal_weight(const double* wm, const double* cue, std::size_t i) {
  if constexpr (kCue)
    return wm[i] * cue[i];
  else
    return wm[i];
}

// std::max and std::min by value: the standard ones return references, whose addresses keep
// the loops from vectorising. Same results: (a < b) ? b : a is what std::max computes.
inline double larger(double a, double b) {
  return a < b ? b : a;
}
inline double smaller(double a, double b) {
  return b < a ? b : a;
}

template <bool kCue>
[[gnu::noinline]] void linearise_cells(const Reactions k, std::size_t n,
                                       const double* __restrict wm, const double* __restrict cue,
                                       const double* __restrict a, const double* __restrict c,
                                       const double* __restrict sub, const double* __restrict in,
                                       double* __restrict rate_s, double* __restrict source_s,
                                       double* __restrict rate_in, double* __restrict source_in,
                                       double* __restrict g_explicit, double* __restrict G0,
                                       double* __restrict F0) {
  const Reactions kr = k;  // in registers: the loop must not reload them from memory
  for (std::size_t i = 0; i < n; ++i) {
    const double basal = basal_weight<kCue>(wm, cue, i);
    const double lambda_s = substrate_loss_rate(kr, a[i], c[i], basal);
    const double B = kr.k3 * c[i];
    // A gain of s (a > a_max) is not a sink: it stays explicit, positive as a source.
    const double g = smaller(lambda_s, 0.0) * sub[i];
    const double lambda_in = kr.k2 * a[i];
    rate_s[i] = larger(lambda_s, 0.0);
    source_s[i] = B - g;
    rate_in[i] = lambda_in;
    source_in[i] = B;
    g_explicit[i] = g;
    G0[i] = lambda_s * sub[i];
    F0[i] = lambda_in * in[i];
  }
}

// a and c receive the realised fluxes; e[i] is the cell's largest relative change of the net
// rates (a separate max pass: a max reduction in the loop would keep it from vectorising).
template <bool kCue>
[[gnu::noinline]] void close_cells(const Reactions k, const std::array<double, kSpecies> floor,
                                   double dt, std::size_t n, const double* __restrict wm,
                                   const double* __restrict cue, double* __restrict a,
                                   double* __restrict c, const double* __restrict sub,
                                   const double* __restrict in, const double* __restrict flux_s,
                                   const double* __restrict flux_in, const double* __restrict B0,
                                   const double* __restrict g_explicit, const double* __restrict G0,
                                   const double* __restrict F0, double* __restrict e) {
  const Reactions kr = k;  // in registers, as the error scales below
  const double fa = floor[kActivator], fc = floor[kComplex], fs = floor[kSubstrate],
               fi = floor[kInhibitor];
  for (std::size_t i = 0; i < n; ++i) {
    const double G = flux_s[i] + g_explicit[i], F = flux_in[i];
    const double a1 = a[i] + dt * (G - F), c1 = c[i] + dt * (F - B0[i]);
    a[i] = a1;
    c[i] = c1;
    const double basal = basal_weight<kCue>(wm, cue, i);
    const auto r = reaction_fluxes(kr, a1, c1, sub[i], in[i], basal);
    const double dG = r.G - G0[i], dF = r.F - F0[i], dB = r.B - B0[i];
    e[i] = larger(
        larger(std::abs(dG - dF) / (fa + std::abs(a1)), std::abs(dF - dB) / (fc + std::abs(c1))),
        larger(std::abs(dB - dG) / (fs + std::abs(sub[i])),
               std::abs(dB - dF) / (fi + std::abs(in[i]))));
  }
}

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
    cell_error_ = Field(s.grid);
    // Error scales from the conserved pools (constant over the run, resumed or not).
    const double area = s.grid.L * s.grid.L;
    const double pool_asc = (integral(s.C[kActivator], s.grid) + integral(s.C[kComplex], s.grid) +
                             integral(s.C[kSubstrate], s.grid)) /
                            area;
    const double pool_inc =
        (integral(s.C[kInhibitor], s.grid) + integral(s.C[kComplex], s.grid)) / area;
    floor_[kActivator] = floor_[kComplex] = floor_[kSubstrate] = std::max(pool_asc, 1e-300);
    floor_[kInhibitor] = std::max(pool_inc, 1e-300);
  }

  void attach(Schedule& schedule) override {
    if (imex_) {
      schedule.species_linearise.push_back({[this](State& s) { linearise(s); }});
      schedule.species_close.push_back({[this](State& s, double dt) { return close(s, dt); }});
      schedule.stability.push_back({[this](const State& s) { return imex_limit(s); }});
      return;
    }
    schedule.species_rhs.push_back(
        {[this](State& s, SpeciesFields& rhs, double) { add_rhs(s, rhs); }});
    schedule.stability.push_back({[this](const State& s) { return limit(s); }});
  }

  nlohmann::json stats() const override {
    if (!imex_) return nlohmann::json::object();
    return {{"largest_error", largest_error_}};
  }

 private:
  // The weight of the basal term k1 w_m in cell i: the cortex weight, scaled by the external
  // cue where `chemotaxis` publishes one.
  double basal(const Field& wm, std::size_t i) const {
    return cue_ ? basal_weight<true>(wm.data(), cue_->data(), i)
                : basal_weight<false>(wm.data(), nullptr, i);
  }

  void add_rhs(const State& s, SpeciesFields& rhs) const {
    const Field& wm = s.geometry.weight_cortex();
    const Field &a = s.C[kActivator], &c = s.C[kComplex];
    const Field &sub = s.C[kSubstrate], &in = s.C[kInhibitor];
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
    return {1.0 / rate, "the largest per-unit reaction rate (1 / dt)"};
  }

  // Under IMEX only the losses of a (k2 in) and c (k3) are explicit.
  DtLimit imex_limit(const State& s) const {
    const double rate = std::max({k_.k3, k_.k2 * s.C[kInhibitor].max(), 1e-30});
    return {1.0 / rate, "explicit losses of a and c (rate 1 / dt)"};
  }

  void linearise(State& s) {
    const Field &a = s.C[kActivator], &c = s.C[kComplex];
    const Field &sub = s.C[kSubstrate], &in = s.C[kInhibitor];
    LinearSink &ls = s.sink[kSubstrate], &li = s.sink[kInhibitor];
    auto* kernel = cue_ ? &linearise_cells<true> : &linearise_cells<false>;
    kernel(k_, a.size(), s.geometry.weight_cortex().data(), cue_ ? cue_->data() : nullptr, a.data(),
           c.data(), sub.data(), in.data(), ls.rate.data(), ls.source.data(), li.rate.data(),
           li.source.data(), G_explicit_.data(), G0_.data(), F0_.data());
    ls.solved = li.solved = false;
  }

  double close(State& s, double dt) {
    Field &a = s.C[kActivator], &c = s.C[kComplex];
    const LinearSink &ls = s.sink[kSubstrate], &li = s.sink[kInhibitor];
    auto* kernel = cue_ ? &close_cells<true> : &close_cells<false>;
    kernel(k_, floor_, dt, a.size(), s.geometry.weight_cortex().data(),
           cue_ ? cue_->data() : nullptr, a.data(), c.data(), s.C[kSubstrate].data(),
           s.C[kInhibitor].data(), ls.flux.data(), li.flux.data(), li.source.data(),
           G_explicit_.data(), G0_.data(), F0_.data(), cell_error_.data());
    double error = cell_error_.max();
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
  Field cell_error_;            // per step: each cell's relative change of the net rates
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
