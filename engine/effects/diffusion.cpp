// `diffusion`: confined diffusion of the four species, D_i div(w_i grad(C_i / w_i)), with
// w = phi for the bulk species (s, in) and w = 4 phi (1 - phi) for the cortex species (a, c).
// Options:
//   scheme: "explicit"   forward Euler (the paper's), dt limited by the confined rate;
//           "stabilised" explicit increment filtered by (1 - dt gamma D lap)^-1 via FFT
//                        (constant-coefficient part implicit); no proven limit: it
//                        contributes dt_max as its limit (default 0.01 s, stable on a frozen
//                        cell; a moving interface needs less: 0.01 s blew up there). The filter
//                        spreads the (signed) increment of the interface into the empty far
//                        field, leaving undershoots up to ~1e-5 of the total there; they
//                        are clipped and the species rescaled to its exact total (reported
//                        as clipped_fraction_max in the stats). More than kMaxClippedFraction
//                        is no filter ripple but a step too large: a named instability;
//           "implicit"   backward Euler, CG with an FFT preconditioner; no diffusion limit.
//           "implicit_cytosol"  the fast cytosolic species (s, in: D ~ 3-6 um^2/s) by backward
//                        Euler (CG), the slow cortical ones (a, c: D ~ 0.1) explicitly; the
//                        limit is then that of a and c, ~40x larger than that of s.
//           "subcycled_cytosol"  s and in sub-cycled inside dt with their own explicit step
//                        (at most kSubcycleSafety of their limit), a species' sink taken
//                        implicitly in each sub-step: C <- (C + tau (D L C + source)) /
//                        (1 + tau rate). Positive, conservative in flux form, and its steady
//                        state is the exact balance; a sub-step costs one stencil, not a CG
//                        solve (two FFTs per iteration): several times cheaper at N <= 128.
//           "legendre_cytosol"  s and in by one RKL2 super-step of dt each (core/
//                        legendre_stages.hpp), the sink inside the stage operator: second
//                        order, conservative, the balance its exact fixed point; its stages
//                        grow as sqrt(dt) (a step 10x longer costs about 3.2x the stages),
//                        where sub-steps grow as dt.
//   gamma (stabilised), cg_tolerance, cg_max_iterations (implicit).
#include <algorithm>
#include <cmath>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "core/confined_diffusion.hpp"
#include "core/fft.hpp"
#include "core/implicit_diffusion.hpp"
#include "effects/effect.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"
#include "scene/simulation.hpp"

namespace amoeba {
namespace {

enum class Scheme {
  explicit_euler,
  stabilised,
  implicit,
  implicit_cytosol,
  subcycled_cytosol,
  legendre_cytosol
};

// Largest negative mass fraction the stabilised filter's far-field ripple may leave (observed
// ~1e-5 at its working dt); more means the step itself is unstable.
constexpr double kMaxClippedFraction = 1e-4;
// Fraction of the explicit limit a cytosolic sub-step takes.
constexpr double kSubcycleSafety = 0.9;
// Super-step stages whose coefficients fit without allocating (dt up to ~1000 explicit limits).
constexpr std::size_t kReservedStages = 64;

class Diffusion final : public Effect {
 public:
  explicit Diffusion(EffectContext& ctx) : grid_(ctx.scene.grid), D_(ctx.scene.D) {
    const Reader& o = ctx.options;
    const std::string scheme = o.read_choice("scheme");
    scheme_ = scheme == "explicit"           ? Scheme::explicit_euler
              : scheme == "stabilised"       ? Scheme::stabilised
              : scheme == "implicit"         ? Scheme::implicit
              : scheme == "implicit_cytosol" ? Scheme::implicit_cytosol
              : scheme == "legendre_cytosol" ? Scheme::legendre_cytosol
                                             : Scheme::subcycled_cytosol;
    const bool cytosol_apart = scheme_ == Scheme::implicit_cytosol ||
                               scheme_ == Scheme::subcycled_cytosol ||
                               scheme_ == Scheme::legendre_cytosol;
    for (int k = 0; k < kSpecies; ++k)
      implicit_species_[k] = scheme_ == Scheme::implicit ||
                             (cytosol_apart && kSpeciesConfinement[k] == Confinement::bulk);
    if (scheme_ == Scheme::stabilised) {
      gamma_ = o.read_number("gamma");
      dt_max_ = o.read_number("dt_max");
      fft_ = std::make_unique<Fft2d>(grid_);
    }
    if (scheme_ == Scheme::implicit || scheme_ == Scheme::implicit_cytosol)
      implicit_.emplace(grid_, o.read_number("cg_tolerance"), o.read_integer("cg_max_iterations"));
    for (auto& op : operators_) op = std::make_unique<ConfinedOperator>(grid_);
    if (scheme_ == Scheme::legendre_cytosol)
      for (auto& st : stages_)
        for (auto* v : {&st.mu, &st.nu, &st.mu_tilde, &st.gamma_tilde})
          v->reserve(kReservedStages + 1);
  }

  void attach(Schedule& schedule) override {
    schedule.stability.push_back({[this](const State& s) { return limit(s); }});
    switch (scheme_) {
      case Scheme::explicit_euler:
        schedule.species_rhs.push_back(
            {[this](State& s, SpeciesFields& rhs, double) { add_rhs(s, rhs); }});
        break;
      case Scheme::stabilised:
        schedule.species_rhs.push_back(
            {[this](State& s, SpeciesFields& rhs, double) { add_rhs(s, rhs); }});
        schedule.species_increment.push_back(
            {[this](State&, SpeciesFields& inc, double dt) { stabilise(inc, dt); }});
        schedule.species_implicit.push_back(
            {[this](State& s, double) { clip_far_field_undershoots(s); }});
        break;
      case Scheme::implicit:
        schedule.species_implicit.push_back(
            {[this](State& s, double dt) { solve_implicit(s, dt); }});
        break;
      case Scheme::implicit_cytosol:
        schedule.species_rhs.push_back(
            {[this](State& s, SpeciesFields& rhs, double) { add_rhs(s, rhs); }});
        schedule.species_implicit.push_back(
            {[this](State& s, double dt) { solve_implicit(s, dt); }});
        break;
      case Scheme::subcycled_cytosol:
      case Scheme::legendre_cytosol:  // the cortex explicit, the cytosol stepped apart
        schedule.species_rhs.push_back(
            {[this](State& s, SpeciesFields& rhs, double) { add_rhs(s, rhs); }});
        if (scheme_ == Scheme::subcycled_cytosol)
          schedule.species_implicit.push_back({[this](State& s, double dt) { subcycle(s, dt); }});
        else
          schedule.species_implicit.push_back({[this](State& s, double dt) { super_step(s, dt); }});
        break;
    }
  }

  nlohmann::json stats() const override {
    if (scheme_ == Scheme::stabilised) return {{"clipped_fraction_max", clipped_fraction_max_}};
    if (scheme_ == Scheme::subcycled_cytosol)
      return {{"substeps", substeps_},
              {"substeps_per_step", solves_ ? double(substeps_) / solves_ : 0.0}};
    if (scheme_ == Scheme::legendre_cytosol)
      return {{"stages", substeps_},
              {"stages_per_step", solves_ ? double(substeps_) / solves_ : 0.0},
              {"stages_max", stages_max_},
              {"clipped_fraction_max", clipped_fraction_max_}};
    if (!implicit_) return nlohmann::json::object();
    return {{"cg_solves", solves_},
            {"cg_iterations", iterations_},
            {"cg_iterations_per_solve", solves_ ? double(iterations_) / solves_ : 0.0},
            {"cg_max_iterations_seen", max_iterations_seen_}};
  }

 private:
  const ConfinedOperator& op(const State& s, Confinement c) const {
    const int k = c == Confinement::cortex ? 0 : 1;
    if (versions_[k] != s.geometry.version()) {
      operators_[k]->rebuild(s.geometry.weight(c));
      versions_[k] = s.geometry.version();
    }
    return *operators_[k];
  }

  void add_rhs(const State& s, SpeciesFields& rhs) const {
    for (int k = 0; k < kSpecies; ++k)
      if (!implicit_species_[k]) op(s, kSpeciesConfinement[k]).add_apply(s.C[k], D_[k], rhs[k]);
  }

  DtLimit limit(const State& s) const {
    if (scheme_ == Scheme::implicit) return {1e30, "implicit: unconditionally stable"};
    if (scheme_ == Scheme::stabilised) return {dt_max_, "stabilised: dt_max"};
    static constexpr std::array<const char*, kSpecies> kExplicit = {
        "explicit confined diffusion of a", "explicit confined diffusion of c",
        "explicit confined diffusion of s", "explicit confined diffusion of in"};
    DtLimit best{1e30, ""};
    for (int k = 0; k < kSpecies; ++k) {
      if (implicit_species_[k]) continue;
      const double dt = 1.0 / (D_[k] * op(s, kSpeciesConfinement[k]).max_rate());
      if (dt < best.dt) best = {dt, kExplicit[k]};
    }
    return best;
  }

  void stabilise(SpeciesFields& increment, double dt) {
    const auto& lap = fft_->laplacian_symbols();
    for (int k = 0; k < kSpecies; ++k) {
      fft_->forward(increment[k]);
      auto* spec = fft_->spectrum();
      const double c = dt * gamma_ * D_[k];
      for (std::size_t m = 0; m < lap.size(); ++m) spec[m] /= 1.0 - c * lap[m];
      fft_->inverse(increment[k]);
    }
  }

  // Negative values set to zero, the rest scaled so that the total is unchanged to round-off.
  void clip_far_field_undershoots(State& s) {
    for (auto& c : s.C) clip_undershoots(c, "stabilised step", "dt too large");
  }

  // More than kMaxClippedFraction of the mass negative is a named instability, `why` its cause.
  void clip_undershoots(Field& c, const char* what, const char* why) {
    double negative = 0, positive = 0;
    for (std::size_t i = 0; i < c.size(); ++i) (c[i] < 0 ? negative : positive) += c[i];
    if (negative == 0 || positive <= 0) return;
    if (-negative > kMaxClippedFraction * positive)
      throw Instability("diffusion", std::string(what) + " left " +
                                         std::to_string(-negative / positive) +
                                         " of a species' mass negative: " + why);
    const double scale = (positive + negative) / positive;
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = c[i] < 0 ? 0.0 : c[i] * scale;
    clipped_fraction_max_ = std::max(clipped_fraction_max_, -negative / positive);
  }

  void subcycle(State& s, double dt) {
    for (int k = 0; k < kSpecies; ++k) {
      if (!implicit_species_[k]) continue;
      const ConfinedOperator& L = op(s, kSpeciesConfinement[k]);
      const int n =
          std::max(1, static_cast<int>(std::ceil(dt * D_[k] * L.max_rate() / kSubcycleSafety)));
      const double tau = dt / n;
      LinearSink* sink = s.sink[k].active() ? &s.sink[k] : nullptr;
      if (sink)
        L.subcycle(s.C[k], D_[k], tau, n, &sink->rate, &sink->source, &sink->flux);
      else
        L.subcycle(s.C[k], D_[k], tau, n, nullptr, nullptr, nullptr);
      if (sink) sink->solved = true;
      ++solves_;
      substeps_ += n;
    }
  }

  // The stages at kSubcycleSafety of the stable step (ConfinedOperator::legendre_stage_count_for).
  void super_step(State& s, double dt) {
    for (int k = 0; k < kSpecies; ++k) {
      if (!implicit_species_[k]) continue;
      const ConfinedOperator& L = op(s, kSpeciesConfinement[k]);
      LinearSink* sink = s.sink[k].active() ? &s.sink[k] : nullptr;
      const int stages =
          L.legendre_stage_count_for(D_[k], dt, sink ? &sink->rate : nullptr, kSubcycleSafety);
      LegendreStages& st = stages_[k];
      if (st.s != stages) set_legendre_stages(st, stages);
      if (sink)
        L.legendre_step(s.C[k], D_[k], dt, st, &sink->rate, &sink->source, &sink->flux);
      else
        L.legendre_step(s.C[k], D_[k], dt, st, nullptr, nullptr, nullptr);
      if (sink) sink->solved = true;
      // The stage polynomial is not a positive operator: next to the interface, where C falls
      // by decades from cell to cell, it leaves far-field undershoots of the size of the local
      // value (~1e-10 of the maximum), clipped as the stabilised scheme's.
      clip_undershoots(s.C[k], "RKL2 super-step",
                       "its stage polynomial is far from positive here (a steep front)");
      ++solves_;
      substeps_ += stages;
      stages_max_ = std::max(stages_max_, stages);
    }
  }

  void solve_implicit(State& s, double dt) {
    for (int k = 0; k < kSpecies; ++k) {
      if (!implicit_species_[k]) continue;
      LinearSink* sink = s.sink[k].active() ? &s.sink[k] : nullptr;
      const CgResult r = implicit_->step(op(s, kSpeciesConfinement[k]), D_[k], dt, s.C[k], sink);
      ++solves_;
      iterations_ += r.iterations;
      max_iterations_seen_ = std::max(max_iterations_seen_, r.iterations);
      if (!r.converged)
        throw Instability("diffusion", "implicit CG for " + std::string(kSpeciesNames[k]) +
                                           " did not converge in " + std::to_string(r.iterations) +
                                           " iterations (residual " +
                                           std::to_string(r.relative_residual) + ")");
    }
  }

  Grid grid_;
  std::array<double, kSpecies> D_;
  Scheme scheme_ = Scheme::explicit_euler;
  std::array<bool, kSpecies> implicit_species_{};  // solved by backward Euler
  double gamma_ = 3, dt_max_ = 0.01;
  std::unique_ptr<Fft2d> fft_;
  std::optional<ImplicitConfinedDiffusion> implicit_;
  // One operator per confinement (cortex, bulk), rebuilt when phi changed.
  mutable std::array<std::unique_ptr<ConfinedOperator>, 2> operators_;
  mutable std::array<std::uint64_t, 2> versions_{~std::uint64_t{0}, ~std::uint64_t{0}};
  // Each species' last super-step coefficients, rebuilt when its s changes, in capacity
  // reserved at construction for kReservedStages (a step allocates nothing below it).
  std::array<LegendreStages, kSpecies> stages_;
  long solves_ = 0, iterations_ = 0, substeps_ = 0;
  double clipped_fraction_max_ = 0;
  int max_iterations_seen_ = 0, stages_max_ = 0;
};

void declare_options(Block& b) {
  b.choice("scheme",
           {"explicit", "stabilised", "implicit", "implicit_cytosol", "subcycled_cytosol",
            "legendre_cytosol"},
           "explicit (forward Euler), stabilised (FFT-filtered increment), implicit (backward "
           "Euler, CG, all species), implicit_cytosol (backward Euler for s and in), "
           "subcycled_cytosol (s and in sub-cycled inside dt, their sinks implicit), "
           "legendre_cytosol (s and in by one RKL2 super-step, their sinks in the stages)")
      .fallback("explicit");
  b.number("gamma", "filter strength").positive().fallback(3.0).only_with("scheme", {"stabilised"});
  b.number("dt_max", "the step it allows")
      .unit("s")
      .positive()
      .fallback(0.01)
      .only_with("scheme", {"stabilised"});
  b.number("cg_tolerance", "relative CG residual")
      .positive()
      .fallback(1e-10)
      .only_with("scheme", {"implicit", "implicit_cytosol"});
  b.integer("cg_max_iterations", "CG iterations per solve")
      .range(1, 100000)
      .fallback(500)
      .only_with("scheme", {"implicit", "implicit_cytosol"});
}

[[maybe_unused]] const bool registered = register_effect({
    .name = "diffusion",
    .rank = 50,
    .description = "confined diffusion of the four species, D div(w grad(C / w))",
    .declare = declare_options,
    .make = make_effect<Diffusion>,
});

}  // namespace

}  // namespace amoeba
