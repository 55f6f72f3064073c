#include "scene/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "input/format.hpp"
#include "scene/reader.hpp"

namespace amoeba {
namespace {

std::string known_effects() {
  std::string list;
  for (const auto& e : effect_registry()) list += (list.empty() ? "" : ", ") + e.name;
  return list;
}

// "flow or prescribed_flow": the registered providers of a capability.
std::string providers_of(Capability c) {
  std::string list;
  for (const auto& e : effect_registry())
    for (Capability p : e.provides)
      if (p == c) list += (list.empty() ? "" : " or ") + e.name;
  return list;
}

// Refuses, by name, a set of effects that cannot work together: a need no enabled effect
// provides, or two effects providing the velocity (which one would the step use?).
void check_couplings(const std::vector<const EffectEntry*>& enabled) {
  auto provider = [&](Capability c, const EffectEntry* other_than) -> const EffectEntry* {
    for (const EffectEntry* e : enabled)
      if (e != other_than)
        for (Capability p : e->provides)
          if (p == c) return e;
    return nullptr;
  };
  for (const EffectEntry* e : enabled) {
    for (Capability need : e->needs)
      if (!provider(need, nullptr))
        throw InputError("scene.effects." + e->name + ": needs " + describe(need) + ", which " +
                         providers_of(need) + " provides; enable it");
    for (Capability p : e->provides)
      if (const EffectEntry* twin = p == Capability::velocity ? provider(p, e) : nullptr)
        throw InputError("scene.effects." + e->name + ": provides " + describe(p) + ", as " +
                         twin->name + " does; enable one of them");
  }
}

std::string fmt(double v) {
  return format_number(v, 4);
}

// Concentrations may dip below zero by round-off only: relative to the species' own maximum.
constexpr double kNegativeTolerance = 1e-10;
// The adaptive integrator's first step (s), before it has an error estimate.
constexpr double kFirstAdaptiveStep = 1e-4;
constexpr double kMinStepFactor = 0.2, kMaxStepFactor = 2.0;

// "effect (what)", as messages and the dt reason name a limit; assigned into `out`, whose
// kept capacity a step reuses.
void describe(std::string& out, const DtLimit& l) {
  if (l.effect.empty())
    out.assign(l.what);
  else
    out.assign(l.effect).append(" (").append(l.what).append(")");
}

std::string described(const DtLimit& l) {
  std::string out;
  describe(out, l);
  return out;
}

}  // namespace

Simulation::Simulation(const Scene& scene)
    : scene_(scene),
      resolved_(scene.resolved),
      integrator_(make_integrator(scene.time.integrator)),
      error_reason_("the error estimate (tolerance " + fmt(scene.time.tolerance) + ")") {
  dt_reason_.reserve(256);
  state_ = std::make_unique<State>(scene_.grid, scene_.eps);
  set_initial_state(scene_, *state_);
  nlohmann::json& resolved_effects = resolved_["effects"] = nlohmann::json::object();
  for (const auto& item : scene_.effects.items()) {
    const std::string name = item.key();  // a plain variable: lambdas may not capture bindings
    const auto& registry = effect_registry();
    if (std::none_of(registry.begin(), registry.end(),
                     [&](const auto& e) { return e.name == name; }))
      throw InputError("scene.effects." + name + ": unknown effect (known: " + known_effects() +
                       ")");
  }
  // Built, and attached, in the registry's order (its place in every stage).
  std::vector<const EffectEntry*> enabled;
  Couplings couplings;
  for (const EffectEntry& entry : effect_registry()) {
    if (!scene_.effects.contains(entry.name)) continue;
    const auto declaration = entry.options();
    Reader reader(scene_.effects[entry.name], "scene.effects." + entry.name,
                  &resolved_effects[entry.name], declaration.get());
    EffectContext context{scene_, *state_, reader, couplings};
    effects_.push_back({entry.name, entry.make(context)});
    reader.finish();
    enabled.push_back(&entry);
  }
  check_couplings(enabled);
  for (auto& e : effects_) {
    e.effect->attach(schedule_);
    schedule_.stamp(e.name);
  }
  if (!schedule_.force.empty() || !schedule_.normal_force.empty()) {
    fx_ = Field(scene_.grid);
    fy_ = Field(scene_.grid);
  }
  if (!schedule_.normal_force.empty()) normal_c_ = Field(scene_.grid);
  const bool species_work = !schedule_.species_rhs.empty() ||
                            !schedule_.species_increment.empty() ||
                            !schedule_.species_implicit.empty();
  if (species_work)
    for (auto& r : rhs_) r = Field(scene_.grid);
  check_feasible();
  check_health();
}

Simulation::~Simulation() = default;

void Simulation::check_feasible() const {
  DtLimit limit;
  try {
    limit = stability_limit();
  } catch (const Instability&) {
    return;  // a physical stop at t = 0 (negative tension): the first step names it, exit 3
  }
  if (scene_.time.dt && *scene_.time.dt > limit.dt)
    throw InputError("scene.time.dt: " + fmt(*scene_.time.dt) + " s exceeds the stability limit " +
                     fmt(limit.dt) + " s of " + described(limit) +
                     " (omit dt to choose it automatically)");
  // The largest step the policy could take now: a run that would need more than kMaxSteps of
  // them is refused before anything is written (an enormous rate or diffusion constant).
  double dt_best = scene_.time.dt ? *scene_.time.dt : scene_.time.safety * limit.dt;
  if (integrator_->adaptive() && !scene_.time.dt) dt_best = std::min(dt_best, scene_.time.dt_max);
  if (std::isfinite(dt_best)) {
    const double steps = (scene_.time.end - state_->t) / dt_best;
    if (steps > kMaxSteps)
      throw InputError("scene.time.end: " + fmt(scene_.time.end) + " s at dt = " + fmt(dt_best) +
                       " s (" + described(limit) + ") would take " + fmt(steps) +
                       " steps, more than the bound of " + fmt(kMaxSteps));
    if (dt_best < scene_.time.dt_min)
      throw InputError("scene.time.dt_min: the stability limit " + fmt(dt_best) + " s of " +
                       described(limit) + " is below dt_min = " + fmt(scene_.time.dt_min) + " s");
  }
}

DtLimit Simulation::stability_limit() const {
  DtLimit best{std::numeric_limits<double>::infinity(), "no effect"};
  for (const auto& hook : schedule_.stability) {
    const DtLimit l = timed(hook, *state_);
    if (l.dt < best.dt) best = {l.dt, l.what, hook.effect};
  }
  return best;
}

double Simulation::next_dt(double t_stop) const {
  double dt;
  if (scene_.time.dt) {
    dt_limiter_ = "time.dt";
    dt_by_stability_ = false;
    stability_dt_ = std::numeric_limits<double>::infinity();
    stability_effect_ = {};
    dt = *scene_.time.dt;
    // Limits change as patterns form and the cell moves: an explicit dt that becomes unstable
    // stops the run with the limit it broke, before it can produce garbage.
    const DtLimit limit = stability_limit();
    if (dt > limit.dt)
      throw Instability("time", "explicit dt = " + fmt(dt) + " s now exceeds the limit " +
                                    fmt(limit.dt) + " s of " + described(limit));
    dt_reason_.assign("time.dt");
  } else {
    const DtLimit limit = stability_limit();
    dt_limiter_ = limit.effect;
    dt_by_stability_ = true;
    dt = scene_.time.safety * limit.dt;
    stability_dt_ = dt;
    stability_effect_ = limit.effect;
    describe(dt_reason_, limit);  // into kept capacity: no allocation at a step
    if (integrator_->adaptive()) {
      // The error controller's proposal; the first step starts small and grows at most 2x a step.
      const double proposal =
          state_->dt_next > 0 ? state_->dt_next : std::max(kFirstAdaptiveStep, scene_.time.dt_min);
      if (proposal < dt) {
        dt = proposal;
        dt_reason_.assign(error_reason_);
        dt_limiter_ = "error estimate";
        dt_by_stability_ = false;
      }
      if (scene_.time.dt_max < dt) {
        dt = scene_.time.dt_max;
        dt_reason_.assign("time.dt_max");
        dt_limiter_ = "time.dt_max";
        dt_by_stability_ = false;
      }
    }
    if (!std::isfinite(dt))
      throw Instability("time", "no effect limits dt and the scene gives none");
    if (dt < scene_.time.dt_min)
      throw Instability("time", "dt = " + fmt(dt) + " s, set by " + dt_reason_ +
                                    ", fell below dt_min = " + fmt(scene_.time.dt_min) +
                                    " s at t = " + fmt(state_->t) + " s: the run cannot finish");
  }
  wanted_dt_ = dt;
  const double remaining = t_stop - state_->t;
  // Land exactly on output times instead of overshooting them by a fraction of a step.
  return remaining < dt * (1 + 1e-9) ? remaining : dt;
}

void Simulation::step(double dt) {
  StepWork work{fx_, fy_, normal_c_, rhs_};
  const double error = integrator_->advance(schedule_, *state_, work, dt);
  last_error_ = error;
  const bool truncated = dt < wanted_dt_ * (1 - 1e-12);
  // A step whose dt did not come from next_dt() (a caller's own) is booked as such.
  if (dt_limiter_.empty())
    step_log_.record(dt, "given by the caller", false, false,
                     std::numeric_limits<double>::infinity(), {});
  else
    step_log_.record(dt, dt_limiter_, dt_by_stability_, truncated, stability_dt_,
                     stability_effect_);
  dt_limiter_ = {};
  if (integrator_->adaptive() && !scene_.time.dt) {
    // Elementary controller for a second-order local error (exponent 1/2), growth at most 2x.
    const double factor =
        std::clamp(0.9 / std::sqrt(std::max(error, 1e-12)), kMinStepFactor, kMaxStepFactor);
    // A step cut short to land on an output time says little about the step size wanted.
    if (!(truncated && error <= 1 && state_->dt_next > 0)) state_->dt_next = dt * factor;
  }
  check_health();
}

void Simulation::check_health() const {
  const State& s = *state_;
  const Grid& g = s.grid;
  auto where = [&](std::size_t i) {
    return " at cell (" + std::to_string(i % g.N) + ", " + std::to_string(i / g.N) +
           "), t = " + fmt(s.t) + " s, step " + std::to_string(s.step);
  };
  // One pass per field (scan(), core/field.hpp): finiteness, and the minimum against the
  // maximum tells a negative beyond round-off. Only a failing field is searched again, for the
  // cell to name.
  auto check = [&](const Field& f, const std::string& name, bool concentration) {
    const FieldRange r = scan(f);
    if (!r.finite) {
      for (std::size_t j = 0; j < f.size(); ++j)
        if (!std::isfinite(f[j])) throw Instability("health", name + " is not finite" + where(j));
    }
    if (concentration && r.lo < -kNegativeTolerance * std::max(r.hi, 0.0)) {
      for (std::size_t j = 0; j < f.size(); ++j)
        if (f[j] == r.lo)
          throw Instability("health", name + " negative (" + fmt(r.lo) + ")" + where(j));
    }
  };
  for (int k = 0; k < kSpecies; ++k)
    check(s.C[k], "species " + std::string(kSpeciesNames[k]), true);
  if (!schedule_.shape.empty()) check(s.phi, "phi", false);
  if (s.has_velocity()) {
    check(s.vx, "vx", false);
    check(s.vy, "vy", false);
  }
}

nlohmann::json Simulation::effect_stats() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, tc] : schedule_.timings())
    out[name] = {{"seconds", tc.first}, {"calls", tc.second}};
  for (const auto& e : effects_) {
    const nlohmann::json stats = e.effect->stats();  // items() refers into it
    for (const auto& [key, value] : stats.items()) out[e.name][key] = value;
  }
  return out;
}

}  // namespace amoeba
