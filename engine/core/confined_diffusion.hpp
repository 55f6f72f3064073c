#pragma once
// Diffusion under a confining potential U = -kT ln w, in flux form: the flux D w grad(C/w) is
// evaluated on faces with the harmonic mean of w, so
//   (L C)_i = D sum_faces c_f (q_j - q_i),  q = C / w,  c_f = w_f / h^2.
// Properties this buys: mass is conserved to round-off (antisymmetric
// face fluxes); C ~ w is an exact equilibrium for any face weight; and the harmonic mean bounds
// c_f by 2 min(w_i, w_j) / h^2, so the explicit rate sum_f c_f / w_i stays below 8 / h^2 even
// next to cells on the weight floor (a geometric mean there blows up).
// In q the operator is symmetric: W dq/dt = D K q with K the weighted graph Laplacian.
#include <vector>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "core/legendre_stages.hpp"

namespace amoeba {

class ConfinedOperator {
 public:
  explicit ConfinedOperator(const Grid& g);
  // Face coefficients and 1/w from the weight. The weight is referenced, not copied (it is the
  // geometry's cached field, rebuilt in place): it must outlive the next rebuild.
  void rebuild(const Field& w);

  const Field& weight() const { return *w_; }
  const Field& inv_weight() const { return inv_w_; }
  // out += D * L C.
  void add_apply(const Field& C, double D, Field& out) const;
  // out += D * K q (q already divided by w).
  void add_apply_q(const Field& q, double D, Field& out) const;
  // n explicit sub-steps of tau of dC/dt = D L C + source - rate C, the loss implicit in each
  //   C <- C + tau (D L C + source - rate C'),  C' = (C + tau (D L C + source)) / (1 + tau rate),
  // in flux form (the diffusive part moves mass between cells only). Without rate and source
  // (null) it is plain forward Euler. `loss` (with a sink) receives the mean loss rate * C' over
  // the sub-steps. One fused pass over memory per sub-step: the stencil of a row is taken from
  // q = C / w of the previous sub-step (double-buffered) while the row is updated and its new q
  // written; the sink's 1 / (1 + tau rate) is formed once for all sub-steps.
  void subcycle(Field& C, double D, double tau, int n, const Field* rate, const Field* source,
                Field* loss) const;
  // One RKL2 super-step of dt (core/legendre_stages.hpp) of the same equation,
  // dC/dt = D L C + source - rate C (plain diffusion with rate and source null), the sink inside
  // the stage operator: st.s stages, stable while dt (2 D max_rate() + max rate) <=
  // (s^2 + s - 2) / 2. `loss` (with a sink) receives the step's mean loss rate * C, built by the
  // stages' own recurrence, so that the mass C loses is exactly loss * dt to round-off. Each stage
  // is one fused pass, as a sub-step: the stencil of a row from the previous stage's q while the
  // row's stage value and its q are written.
  void legendre_step(Field& C, double D, double dt, const LegendreStages& st, const Field* rate,
                     const Field* source, Field* loss) const;
  // The stages legendre_step needs for dt: from the stage operator's spectral bound
  // 2 D max_rate() + max rate (Gershgorin in the weighted norm; the sink is diagonal), at
  // `safety` (< 1) of the stable step.
  int legendre_stage_count_for(double D, double dt, const Field* rate, double safety) const;
  // out = diag * x - D * K x (the backward-Euler matrix W' + dt D K with D -> -dt D), and
  // returns x . out: the CG's matrix product and its curvature, on the one stencil.
  double apply_shifted(const Field& x, const Field& diag, double D, Field& out) const;
  // max_i sum_f c_f / w_i: forward Euler keeps C >= 0 iff dt * D * max_rate() <= 1.
  double max_rate() const { return max_rate_; }
  // Diagonal of K (sum_f c_f, positive) for preconditioners.
  const Field& diagonal() const { return diag_; }

 private:
  Grid grid_;
  const Field* w_ = nullptr;
  Field inv_w_, c_east_, c_north_, diag_;
  mutable Field q_, q_next_, inv_denominator_;  // scratch
  mutable std::vector<double> row_;             // one row of D L C
  // The super-step's stage values and loss recurrences (allocated on first use).
  mutable Field y0_, m0_, ya_, yb_, yc_, la_, lb_, lc_, zero_;
  double max_rate_ = 0;
};

}  // namespace amoeba
