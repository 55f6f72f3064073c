#pragma once
// A physics effect is a unit that a scene enables by name; the equations, signs and pitfalls of
// the model they implement together are in engine/MODEL.md. At construction it validates its
// options and reads the physical parameters it needs; attach() then adds its hooks to the stages
// of the step it takes part in. The time loop visits only those lists, so an effect that is off
// costs nothing and appears nowhere (Schedule::names lists who joined what).
//
// Stages of one step, in order:
//   species_linearise  -> (imex integrator) stiff losses linear in a species go into its sink
//                         (core/linear_sink.hpp), from the state at the start of the step
//   stability          -> each hook returns a dt limit; the step uses the smallest
//   normal_force       -> hooks add the magnitude c of a normal interface force c n delta
//                         (per cell, or box-wide); the loop applies the sum as -c grad phi
//                         in one pass, which also initialises the force field
//   force              -> hooks add interface/body forces into ONE force field
//   flow               -> solves v from the accumulated force (one projection)
//   species_rhs        -> explicit right-hand sides of the four species (flux forms, reactions);
//                         dt is given for space-time schemes (Courant-corrected advection)
//   species_increment  -> may filter the Euler increment dt*rhs (stabilised diffusion)
//   species_implicit   -> implicit solves after the explicit update (implicit diffusion, with
//                         the species' sink when it has one)
//   species_close      -> (imex) partners of the sinks receive the realised fluxes; each hook
//                         returns its normalised local error estimate (<= 1 meets the
//                         tolerance), from which the next dt follows
//   shape              -> evolves phi (transport, reinitialisation)
//   after_step         -> bookkeeping once t has advanced (co-moving shift, fault injection)
#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/field.hpp"
#include "core/species.hpp"
#include "core/state.hpp"
#include "scene/options.hpp"

namespace amoeba {

struct Scene;
class Reader;

// A stability limit and what imposes it (quoted when an explicit dt is refused). Asked for at
// every step, so it holds views of strings that outlive it (literals, the hook's effect name),
// never a string composed per step: a step allocates nothing.
struct DtLimit {
  double dt;
  std::string_view what;
  std::string_view effect = {};  // who imposed it (filled by the simulation from the hook)
};

// What `normal_force` hooks add to: f = c n delta = -(c + uniform) grad phi, one pass for all.
struct NormalForce {
  Field& c;            // per cell
  double uniform = 0;  // box-wide
};

template <class Fn>
struct Hook {
  Fn fn;
  // Whose hook it is: stamped by the simulation after the effect's attach(), never written
  // by the effect itself.
  std::string effect = {};
  // Wall time spent in this hook (the per-effect breakdown); mutable so that the read-only
  // stability queries are booked too.
  mutable double seconds = 0;
  mutable long calls = 0;
};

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

struct Schedule {
  std::vector<Hook<std::function<DtLimit(const State&)>>> stability;
  std::vector<Hook<std::function<void(State&)>>> species_linearise;
  std::vector<Hook<std::function<void(State&, NormalForce&)>>> normal_force;
  std::vector<Hook<std::function<void(State&, Field& fx, Field& fy)>>> force;
  std::vector<Hook<std::function<void(State&, const Field& fx, const Field& fy, double dt)>>> flow;
  std::vector<Hook<std::function<void(State&, SpeciesFields& rhs, double dt)>>> species_rhs;
  std::vector<Hook<std::function<void(State&, SpeciesFields& increment, double dt)>>>
      species_increment;
  std::vector<Hook<std::function<void(State&, double dt)>>> species_implicit;
  std::vector<Hook<std::function<double(State&, double dt)>>> species_close;
  std::vector<Hook<std::function<void(State&, double dt)>>> shape;
  std::vector<Hook<std::function<void(State&)>>> after_step;

  // stage name -> effects in that stage, in call order.
  std::map<std::string, std::vector<std::string>> names() const;
  // effect name -> {seconds, calls} summed over its hooks.
  std::map<std::string, std::pair<double, long>> timings() const;
  // Names every hook not yet named (those the effect just attached) after `effect`.
  void stamp(const std::string& effect);
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual void attach(Schedule& schedule) = 0;
  // Effect-specific counters for the run log and the HDF5 attributes (e.g. CG iterations).
  virtual nlohmann::json stats() const { return nlohmann::json::object(); }
};

// What an effect hands to other effects. The registry states who provides and who needs or
// uses each; the simulation checks once at load that every need is met and that no two enabled
// effects provide the velocity.
enum class Capability {
  velocity,        // the fluid velocity (cell and face values), set every step
  flow_solver,     // a flow solve that takes the drag term into its implicit symbol
  drag,            // the drag term beta v, for the flow's implicit symbol
  cell_centred,    // the cell is kept at the box centre (within one grid cell)
  activation_cue,  // a field scaling the basal activation k1 (an external cue)
};
// "a velocity", "a flow solver", "the drag term": for messages.
const char* describe(Capability c);

// The facts providers publish at construction, read by the effects after them in the registry
// order (effects never read each other's options).
struct Couplings {
  double drag_beta = 0;       // Capability::drag: the drag coefficient, 0 without drag
  bool flow_inertia = false;  // Capability::flow_solver: the flow keeps dv/dt (model transient)
  const Field* activation_cue = nullptr;  // Capability::activation_cue: k1 -> k1 cue(x); null: 1
};

// What a factory gets: the scene (physical parameters), the state (to allocate fields it
// needs), a Reader over its own options block (effects.NAME, read through its declaration),
// and the couplings.
struct EffectContext {
  const Scene& scene;
  State& state;
  const Reader& options;
  Couplings& couplings;
};

using EffectFactory = std::unique_ptr<Effect> (*)(EffectContext&);

// What an effect's own file registers about it (register_effect), and all the simulation and
// the schema know of it.
struct EffectEntry {
  std::string name;
  // Its place in the call order within every stage and in the order of construction (providers
  // publish their couplings before the effects that use them): part of the numerics, so every
  // rank is stated in its effect's file and no two are equal (effects/registry.cpp says why).
  int rank = 0;
  std::string description;            // one line: what the effect adds
  void (*declare)(Block&) = nullptr;  // declares its options; null: it has none
  EffectFactory make = nullptr;
  std::vector<Capability> provides = {};
  std::vector<Capability> needs = {};  // refused at load without an enabled provider
  std::vector<Capability> uses = {};   // read when an enabled effect provides it
  // Its options block (description and declarations), made once at registration.
  std::shared_ptr<const Block> block = {};
  std::shared_ptr<const Block> options() const { return block; }
};

// Adds an effect to the registry, from a static initialiser in the effect's own file:
//   [[maybe_unused]] const bool registered = register_effect({.name = "x", .rank = 10, ...});
// Adding an effect is its file and its test; nothing central changes.
bool register_effect(EffectEntry entry);

template <class T>
std::unique_ptr<Effect> make_effect(EffectContext& ctx) {
  return std::make_unique<T>(ctx);
}

// Every registered effect, by rank: the order in which the enabled effects are built and in
// which their hooks run within every stage.
const std::vector<EffectEntry>& effect_registry();

}  // namespace amoeba
