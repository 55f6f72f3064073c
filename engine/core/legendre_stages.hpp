#pragma once
// The second-order Runge-Kutta-Legendre (RKL2) super-step of Meyer, Balsara and Aslam (2014)
// for y' = M(y), M affine with a real, non-positive spectrum: s explicit stages
//   Y_0 = y,  Y_1 = Y_0 + mu~_1 dt M(Y_0),
//   Y_j = mu_j Y_{j-1} + nu_j Y_{j-2} + (1 - mu_j - nu_j) Y_0 + mu~_j dt M(Y_{j-1})
//         + gamma~_j dt M(Y_0),  j = 2..s,   y(dt) ~ Y_s,
// stable while dt |lambda|max <= (s^2 + s - 2) / 2: the stages grow as sqrt(dt), where
// explicit sub-steps grow as dt. Every stage's coefficients sum to one, so a fixed point of M
// is kept exactly at any dt, and a linear invariant (mass) is kept to round-off.
#include <vector>

namespace amoeba {

struct LegendreStages {
  int s = 0;
  // Indexed by stage j = 1..s (entry 0 unused); nu, gamma~ from j = 2.
  std::vector<double> mu, nu, mu_tilde, gamma_tilde;
};

// The stages for a step of `dt_over_explicit` times the forward-Euler limit 2 / |lambda|max
// (at least 2 stages, the method's minimum).
int legendre_stage_count(double dt_over_explicit);
LegendreStages legendre_stages(int s);
// The same into `st`, reusing its vectors' capacity (no allocation within it: a step's).
void set_legendre_stages(LegendreStages& st, int s);

}  // namespace amoeba
