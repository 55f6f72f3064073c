#pragma once
// A stiff loss of a species that is linear in that species, -rate * C, together with the
// explicit gain that balances it, as an IMEX step treats it:
//   C^{n+1} = C* + dt (source - rate C^{n+1})   (+ implicit diffusion, if any, in one solve).
// The effect that owns the kinetics fills rate (>= 0) and source (>= 0) before the step; the
// solver leaves the realised loss rate * C^{n+1} in `flux`, so that the partner species gain
// exactly what this one lost (both totals conserved to round-off whatever the solver's
// tolerance). An empty `rate` means the species has no such sink.
#include "core/field.hpp"

namespace amoeba {

struct LinearSink {
  Field rate, source, flux;
  bool solved = false;  // set by whoever solved it this step

  bool active() const { return !rate.empty(); }
};

// Without implicit diffusion the solve is diagonal, cell by cell.
inline void solve_sink_locally(double dt, LinearSink& sink, Field& C) {
  for (std::size_t i = 0; i < C.size(); ++i) {
    const double c_new = (C[i] + dt * sink.source[i]) / (1.0 + dt * sink.rate[i]);
    sink.flux[i] = sink.rate[i] * c_new;
    C[i] += dt * (sink.source[i] - sink.flux[i]);
  }
  sink.solved = true;
}

}  // namespace amoeba
