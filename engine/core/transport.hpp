#pragma once
// Conservative, bounded transport of a cell-centred scalar by face velocities: the flux through
// each face is u_face * q_face with q_face a van Leer-limited upwind reconstruction (MUSCL).
// The update is in flux form, so the total of q changes only by round-off; with the limiter and
// the CFL limit below, forward Euler creates no new extrema.
#include "core/field.hpp"
#include "core/grid.hpp"

namespace amoeba {

// Average cell-centred velocities to faces (east face of cell i: between i and i+1).
void face_velocities(const Grid& g, const Field& vx, const Field& vy, Field& u_east,
                     Field& v_north);

// rhs += -div(v q), evaluated on faces. With the step dt > 0 the reconstructed slope is scaled
// by (1 - Courant number), the flux-limited Lax-Wendroff form: second order in space and time
// under forward Euler (plain MUSCL with forward Euler flattens smooth profiles, an error that
// grows with the number of steps). dt = 0 gives the semi-discrete MUSCL flux.
void add_advection_rhs(const Grid& g, const Field& q, const Field& u_east, const Field& v_north,
                       Field& rhs, double dt = 0);

// Largest stable forward-Euler step for add_advection_rhs: sum of the Courant numbers in x and
// y at most 1/2 (Harten's condition for a limiter bounded by 2). Infinite for v = 0.
double advection_dt_limit(const Grid& g, const Field& u_east, const Field& v_north);

}  // namespace amoeba
