#include "scene/integrator.hpp"

#include <algorithm>

namespace amoeba {
namespace {

// The normal_force and force stages into the one force field, then the flow.
void forces_and_flow(const Schedule& schedule, State& s, StepWork& w, double dt) {
  if (!w.fx.empty()) {
    if (!schedule.normal_force.empty()) {
      w.normal_c.fill(0);
      NormalForce normal{w.normal_c};
      for (auto& h : schedule.normal_force) timed(h, s, normal);
      // Written, not added: this pass is also the force field's initialisation.
      set_normal_force(s.geometry, w.normal_c, normal.uniform, w.fx, w.fy);
    } else {
      w.fx.fill(0);
      w.fy.fill(0);
    }
    for (auto& h : schedule.force) timed(h, s, w.fx, w.fy);
  }
  for (auto& h : schedule.flow) timed(h, s, w.fx, w.fy, dt);
}

// The explicit species update C* = C + dt rhs (filtered if an effect joined species_increment),
// then the implicit solves.
void species_step(const Schedule& schedule, State& s, StepWork& w, double dt) {
  if (w.rhs[0].empty()) return;
  for (auto& r : w.rhs) r.fill(0);
  for (auto& h : schedule.species_rhs) timed(h, s, w.rhs, dt);
  if (schedule.species_increment.empty()) {  // forward Euler in one pass
    for (int k = 0; k < kSpecies; ++k) {
      double* c = s.C[k].data();
      const double* r = w.rhs[k].data();
      for (std::size_t i = 0; i < s.C[k].size(); ++i) c[i] += dt * r[i];
    }
  } else {  // the increment dt * rhs is filtered before it is added
    for (auto& r : w.rhs)
      for (std::size_t i = 0; i < r.size(); ++i) r[i] *= dt;
    for (auto& h : schedule.species_increment) timed(h, s, w.rhs, dt);
    for (int k = 0; k < kSpecies; ++k)
      for (std::size_t i = 0; i < s.C[k].size(); ++i) s.C[k][i] += w.rhs[k][i];
  }
  for (auto& h : schedule.species_implicit) timed(h, s, dt);
}

void shape_and_finish(const Schedule& schedule, State& s, double dt) {
  for (auto& h : schedule.shape) timed(h, s, dt);
  s.t += dt;
  ++s.step;
  for (auto& h : schedule.after_step) timed(h, s);
}

class ForwardEuler final : public Integrator {
 public:
  double advance(const Schedule& schedule, State& s, StepWork& w, double dt) const override {
    forces_and_flow(schedule, s, w, dt);
    species_step(schedule, s, w, dt);
    shape_and_finish(schedule, s, dt);
    return 0;
  }
  bool adaptive() const override { return false; }
};

class ImexEuler final : public Integrator {
 public:
  double advance(const Schedule& schedule, State& s, StepWork& w, double dt) const override {
    for (auto& h : schedule.species_linearise) timed(h, s);
    forces_and_flow(schedule, s, w, dt);
    species_step(schedule, s, w, dt);
    // Sinks of species that no implicit diffusion solved (explicit or no diffusion) are
    // diagonal: solved cell by cell.
    for (int k = 0; k < kSpecies; ++k)
      if (s.sink[k].active() && !s.sink[k].solved) solve_sink_locally(dt, s.sink[k], s.C[k]);
    double error = 0;
    for (auto& h : schedule.species_close) error = std::max(error, timed(h, s, dt));
    shape_and_finish(schedule, s, dt);
    return error;
  }
  bool adaptive() const override { return true; }
};

}  // namespace

std::unique_ptr<Integrator> make_integrator(TimePolicy::Integrator kind) {
  if (kind == TimePolicy::Integrator::imex) return std::make_unique<ImexEuler>();
  return std::make_unique<ForwardEuler>();
}

}  // namespace amoeba
