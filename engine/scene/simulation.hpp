#pragma once
// The time loop of one scene: builds the enabled effects, joins their hooks into the stages of
// the step (effects/effect.hpp), picks dt from their stability limits, and stops with a named
// reason the moment a field goes non-finite or a concentration negative beyond round-off.
#include <nlohmann/json.hpp>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/state.hpp"
#include "effects/effect.hpp"
#include "scene/integrator.hpp"
#include "scene/scene.hpp"
#include "scene/step_log.hpp"

namespace amoeba {

// Why a run stopped: `numerical` (a finer grid or a tighter tolerance may get through) or
// `model` (the equations themselves are ill-posed there, e.g. negative tension: no resolution
// helps, so a sweep does not retry it).
enum class StopCause { numerical, model };

// A run that cannot go on: which effect (or check) stopped it, why, and of which cause.
struct Instability : std::runtime_error {
  Instability(std::string effect_name, const std::string& what,
              StopCause stop_cause = StopCause::numerical)
      : std::runtime_error(effect_name + ": " + what),
        effect(std::move(effect_name)),
        cause(stop_cause) {}
  std::string effect;
  StopCause cause;
};

inline const char* cause_name(StopCause c) {
  return c == StopCause::model ? "model" : "numerical";
}

class Simulation {
 public:
  // Throws InputError for invalid effect options or an explicit dt above the stability limit.
  explicit Simulation(const Scene& scene);
  ~Simulation();

  State& state() { return *state_; }
  const State& state() const { return *state_; }
  const Scene& scene() const { return scene_; }
  const Schedule& schedule() const { return schedule_; }
  // The scene with every default filled in, effect options included.
  const nlohmann::json& resolved() const { return resolved_; }

  // Smallest stability limit over the enabled effects (infinite if none).
  DtLimit stability_limit() const;
  // The dt the policy takes now: the fixed dt; or safety * limit, and under an adaptive
  // integrator at most the error controller's proposal and time.dt_max; never past `t_stop`.
  // Throws Instability when that dt is below time.dt_min.
  double next_dt(double t_stop) const;
  void step(double dt);  // throws Instability
  // What set the dt of the last next_dt() (a stability limit, the error estimate, dt_max).
  const std::string& dt_reason() const { return dt_reason_; }
  // Normalised local error estimate of the last step (0 when the integrator has none).
  double last_error() const { return last_error_; }

  nlohmann::json effect_stats() const;  // per effect: its counters and wall time
  // What set dt and how it was distributed over this process's steps.
  const StepLog& step_log() const { return step_log_; }

 private:
  void check_health() const;
  // Refuses (InputError) a fixed dt above the stability limit, a limit below time.dt_min, or a
  // run that would need more than kMaxSteps steps.
  void check_feasible() const;

  Scene scene_;
  nlohmann::json resolved_;
  std::unique_ptr<State> state_;
  std::unique_ptr<Integrator> integrator_;
  struct NamedEffect {
    std::string name;
    std::unique_ptr<Effect> effect;
  };
  std::vector<NamedEffect> effects_;  // in the registry's order
  Schedule schedule_;
  Field fx_, fy_;      // the one force field; allocated only if an effect joined a force stage
  Field normal_c_;     // summed normal-force magnitude; only if an effect joined normal_force
  SpeciesFields rhs_;  // allocated only if an effect joined a species stage
  mutable double wanted_dt_ = 0;
  mutable std::string dt_reason_;  // the policy's dt before landing on an output time
  std::string error_reason_;       // dt_reason_ when the error estimate sets dt
  // Its category, for the step log: a policy name, or the effect whose stability limit set it
  // (views of literals and of the hooks' effect names, which live as long as the simulation).
  mutable std::string_view dt_limiter_;
  mutable bool dt_by_stability_ = false;
  mutable double stability_dt_ = 0;  // safety x the stability limit at that step, and who set it
  mutable std::string_view stability_effect_;
  StepLog step_log_;
  double last_error_ = 0;
};

// Initial phi and species of a scene (scene/initial.cpp).
void set_initial_state(const Scene& scene, State& state);

}  // namespace amoeba
