#include "scene/simulation.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "scene/reader.hpp"

namespace amoeba {
namespace {

// Runs one hook and books its wall time against its effect.
template <class H, class... Args>
auto timed(const H& hook, Args&&... args) {
  struct Book {
    const H& hook;
    std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
    ~Book() {
      hook.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ++hook.calls;
    }
  } book{hook};
  return hook.fn(std::forward<Args>(args)...);
}

std::string known_effects() {
  std::string list;
  for (const auto& [name, factory] : effect_registry()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

// Concentrations may dip below zero by round-off only: relative to the species' own maximum.
constexpr double kNegativeTolerance = 1e-10;

}  // namespace

Simulation::Simulation(const Scene& scene) : scene_(scene), resolved_(scene.resolved) {
  state_ = std::make_unique<State>(scene_.grid, scene_.eps);
  set_initial_state(scene_, *state_);
  nlohmann::json& resolved_effects = resolved_["effects"] = nlohmann::json::object();
  for (const auto& [name, options] : scene_.effects.items()) {
    const auto it = effect_registry().find(name);
    if (it == effect_registry().end())
      throw InputError("scene.effects." + name + ": unknown effect (known: " + known_effects() +
                       ")");
    Reader reader(options, "scene.effects." + name, &resolved_effects[name]);
    EffectContext context{scene_, *state_, reader};
    effects_.push_back(it->second(context));
    reader.finish();
  }
  for (auto& e : effects_) e->attach(schedule_);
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
  if (scene_.time.dt) {
    const DtLimit limit = stability_limit();
    if (*scene_.time.dt > limit.dt)
      throw InputError("scene.time.dt: " + fmt(*scene_.time.dt) + " s exceeds the stability limit " +
                       fmt(limit.dt) + " s of " + limit.what +
                       " (omit dt to choose it automatically)");
  }
  check_health();
}

Simulation::~Simulation() = default;

DtLimit Simulation::stability_limit() const {
  DtLimit best{std::numeric_limits<double>::infinity(), "no effect"};
  for (const auto& hook : schedule_.stability) {
    DtLimit l = timed(hook, *state_);
    if (l.dt < best.dt) best = {l.dt, hook.effect + " (" + l.what + ")"};
  }
  return best;
}

double Simulation::next_dt(double t_stop) const {
  double dt;
  if (scene_.time.dt) {
    dt = *scene_.time.dt;
    // Limits change as patterns form and the cell moves: an explicit dt that becomes unstable
    // stops the run with the limit it broke, before it can produce garbage.
    const DtLimit limit = stability_limit();
    if (dt > limit.dt)
      throw Instability("time", "explicit dt = " + fmt(dt) + " s now exceeds the limit " +
                                    fmt(limit.dt) + " s of " + limit.what);
  } else {
    const DtLimit limit = stability_limit();
    if (!std::isfinite(limit.dt))
      throw Instability("time", "no effect limits dt and the scene gives none");
    dt = scene_.time.safety * limit.dt;
  }
  const double remaining = t_stop - state_->t;
  // Land exactly on output times instead of overshooting them by a fraction of a step.
  return remaining < dt * (1 + 1e-9) ? remaining : dt;
}

void Simulation::step(double dt) {
  State& s = *state_;
  accumulate_forces();
  for (auto& h : schedule_.flow) timed(h, s, fx_, fy_, dt);
  if (!rhs_[0].empty()) {
    for (auto& r : rhs_) r.fill(0);
    for (auto& h : schedule_.species_rhs) timed(h, s, rhs_, dt);
    if (schedule_.species_increment.empty()) {  // forward Euler in one pass
      for (int k = 0; k < kSpecies; ++k)
        for (std::size_t i = 0; i < s.C[k].size(); ++i) s.C[k][i] += dt * rhs_[k][i];
    } else {  // the increment dt * rhs is filtered before it is added
      for (auto& r : rhs_)
        for (std::size_t i = 0; i < r.size(); ++i) r[i] *= dt;
      for (auto& h : schedule_.species_increment) timed(h, s, rhs_, dt);
      for (int k = 0; k < kSpecies; ++k)
        for (std::size_t i = 0; i < s.C[k].size(); ++i) s.C[k][i] += rhs_[k][i];
    }
    for (auto& h : schedule_.species_implicit) timed(h, s, dt);
  }
  for (auto& h : schedule_.shape) timed(h, s, dt);
  s.t += dt;
  ++s.step;
  for (auto& h : schedule_.after_step) timed(h, s);
  check_health();
}

void Simulation::accumulate_forces() {
  State& s = *state_;
  if (fx_.empty()) return;
  if (!schedule_.normal_force.empty()) {
    normal_c_.fill(0);
    NormalForce normal{normal_c_};
    for (auto& h : schedule_.normal_force) timed(h, s, normal);
    // Written, not added: this pass is also the force field's initialisation.
    set_normal_force(s.geometry, normal_c_, normal.uniform, fx_, fy_);
  } else {
    fx_.fill(0);
    fy_.fill(0);
  }
  for (auto& h : schedule_.force) timed(h, s, fx_, fy_);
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
        if (!std::isfinite(f[j]))
          throw Instability("health", name + " is not finite" + where(j));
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
  std::size_t k = 0;
  for (const auto& [name, options] : scene_.effects.items()) {
    const nlohmann::json stats = effects_[k]->stats();
    for (const auto& [key, value] : stats.items()) out[name][key] = value;
    ++k;
  }
  return out;
}

}  // namespace amoeba
