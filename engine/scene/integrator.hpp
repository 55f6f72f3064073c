#pragma once
// How one step advances the state: which stages of the schedule (effects/effect.hpp) run and in
// which order. A scene selects one by name (time.integrator):
//   forward_euler  the paper's scheme: every term explicit in one Euler update of the species
//                  (implicit diffusion schemes solve after it). The reactions' stiffness (k2 a up
//                  to ~900 /s with a patch) pins dt near 1e-3 s.
//   imex           IMEX Euler: the stiff reaction losses, linear in the species that loses
//                  (species_linearise), are implicit in the same solve as the cytosolic
//                  diffusion; transport, the cortical diffusion and the mild losses of a and c
//                  are explicit. First order, exact in its steady states at any dt (the
//                  reaction-diffusion balance of the inhibitor in a patch is held however
//                  large dt k2 a is), conservative to round-off, positive within the explicit
//                  limits; dt follows an error estimate (species_close).
// Why not Strang splitting of the reactions: the reaction-only sub-problem is far from the
// balance that diffusion maintains (k2 a ~ 200-900 /s against the supply of in), so every
// half-step is a fast transient; an embedded estimate then held dt near 2e-3 s, and at large
// dt the split scheme's steady state misses the balance by a factor ~ exp(-k2 a dt / 2).
#include <memory>

#include "core/field.hpp"
#include "core/species.hpp"
#include "core/state.hpp"
#include "effects/effect.hpp"
#include "scene/scene.hpp"

namespace amoeba {

// Work fields the loop owns (empty when no effect joined the stage that uses them).
struct StepWork {
  Field& fx;
  Field& fy;
  Field& normal_c;  // summed normal-force magnitude (normal_force stage)
  SpeciesFields& rhs;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Advances the state by dt (t and step included). Returns the largest normalised local error
  // estimate of the step (<= 1 meets the tolerance; 0 when the scheme estimates none).
  virtual double advance(const Schedule& schedule, State& state, StepWork& work,
                         double dt) const = 0;
  // Whether advance() returns an error estimate that should choose dt.
  virtual bool adaptive() const = 0;
};

std::unique_ptr<Integrator> make_integrator(TimePolicy::Integrator kind);

}  // namespace amoeba
