#pragma once
// Everything that evolves in a run. Velocity and pressure exist only once an effect asks for
// them (require_velocity), so a frozen reaction-diffusion scene allocates neither.
#include <array>

#include "core/field.hpp"
#include "core/geometry.hpp"
#include "core/grid.hpp"
#include "core/linear_sink.hpp"
#include "core/species.hpp"

namespace amoeba {

struct State {
  explicit State(const Grid& g, double interface_width)
      : grid(g), eps(interface_width), phi(g), geometry(grid, phi) {
    for (auto& c : C) c = Field(g);
  }
  State(const State&) = delete;
  State& operator=(const State&) = delete;

  Grid grid;
  double eps;  // interface width of the tanh profile
  double t = 0;
  long step = 0;
  // The step the adaptive integrator's error controller proposes next (0: none yet). Part of
  // the state so that a resumed run takes the same steps as an uninterrupted one.
  double dt_next = 0;
  Field phi;
  SpeciesFields C;  // concentrations, indexed kActivator, kComplex, kSubstrate, kInhibitor
  // Velocity at cell centres and on faces (east face of cell i: between i and i+1; north face
  // likewise), and pressure. Empty until require_velocity(). Whatever provides the velocity
  // (flow, prescribed_flow) fills all four velocity fields each step; transport reads faces.
  Field vx, vy, u_east, v_north, p;
  // Physical coordinates of the box corner: the co-moving box shifts by whole cells and adds
  // the shift here, so that positions stay continuous.
  std::array<double, 2> origin{0.0, 0.0};
  Geometry geometry;
  // Linearised stiff sinks of the IMEX integrator, per species (empty unless an effect asked for
  // them): step work shared by the kinetics that fill them and the solver that solves them.
  std::array<LinearSink, kSpecies> sink;

  bool has_velocity() const { return !vx.empty(); }
  void require_velocity() {
    if (vx.empty()) {
      vx = Field(grid);
      vy = Field(grid);
      u_east = Field(grid);
      v_north = Field(grid);
      p = Field(grid);
    }
  }
  // Call after every change of phi: invalidates the cached geometry.
  void phi_changed() { geometry.phi_changed(); }
};

}  // namespace amoeba
