#pragma once
// Conservative, bounded transport of a cell-centred scalar by face velocities: the flux through
// each face is u_face * q_face with q_face a van Leer-limited upwind reconstruction (MUSCL).
// The update is in flux form, so the total of q changes only by round-off; with the limiter and
// the CFL limit below, forward Euler creates no new extrema.
#include <span>
#include <vector>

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
// One field, through a temporary Advector: for tests and one-off use; hot loops keep an Advector.
void add_advection_rhs(const Grid& g, const Field& q, const Field& u_east, const Field& v_north,
                       Field& rhs, double dt = 0);

// The same fluxes for several fields in one sweep: the upwind side and the Courant factor of
// each face are computed once and shared by all fields; rows are copied into ghost-padded
// scratch so the inner loops are contiguous (no periodic index per access). Results equal
// add_advection_rhs field by field, bit for bit.
class Advector {
 public:
  explicit Advector(const Grid& g);
  // rhs[k] += -div(v q[k]) for every k (q.size() == rhs.size()).
  void add_rhs(std::span<const Field* const> q, const Field& u_east, const Field& v_north,
               std::span<Field* const> rhs, double dt);

 private:
  void reserve(std::size_t fields);
  Grid grid_;
  std::size_t n_ = 0;
  // Per face of the current row: velocity and slope factor (1 - Courant) / 2.
  std::vector<double> fe_, fn_;
  std::vector<double> ext_;            // one ghost-padded row: 1 cell west, 2 east
  std::vector<double> east_;           // east fluxes of the row, 1 ghost (the west face) first
  std::vector<double> north_, south_;  // north fluxes of this and the previous row, per field
  std::vector<int> m1_, p1_, p2_;      // periodic row neighbours
};

// Largest stable forward-Euler step for add_advection_rhs: sum of the Courant numbers in x and
// y at most 1/2 (Harten's condition for a limiter bounded by 2). Infinite for v = 0.
double advection_dt_limit(const Grid& g, const Field& u_east, const Field& v_north);

}  // namespace amoeba
