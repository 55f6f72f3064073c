#pragma once
// The four mass-conserving reaction terms of the model:
//   G = s (1 - a/a_max) (k1 w_m + k11 a + k12 c),   F = k2 a in,   B = k3 c
//   R_s = B - G,  R_a = G - F,  R_c = F - B,  R_in = B - F.
// Every term moves mass between species, so s + a + c and in + c are conserved exactly. The
// basal term is localised to the cortex by the cortex weight w_m (taken literally, k1 s would
// activate substrate throughout the cytoplasm).
//
// Stiffness: with a patch present the inhibitor's loss rate k2 a reaches ~900 /s and the
// substrate's (1 - a/a_max)(k11 a + ...) ~50 /s, which pins forward Euler at dt ~ 1e-3 s while
// the pattern evolves over ~100 s. Both stiff losses are linear in the species that loses:
// G = lambda_s s and F = lambda_in in with lambda_s = (1 - a/a_max)(k1 w_m + k11 a + k12 c) and
// lambda_in = k2 a. The IMEX integrator takes them implicitly in s and in (with a and c at the
// start of the step), in the same solve as the cytosolic diffusion, and the non-stiff losses
// of a (rate k2 in) and c (rate k3) explicitly.
#include <array>

namespace amoeba {

struct Reactions {
  double k1 = 0, k11 = 0, k12 = 0, k2 = 0, k3 = 0, a_max = 1;
};

// The three reaction fluxes of one cell.
struct ReactionFluxes {
  double G, F, B;
};

inline ReactionFluxes reaction_fluxes(const Reactions& k, double a, double c, double s, double in,
                                      double wm) {
  return {s * (1.0 - a / k.a_max) * (k.k1 * wm + k.k11 * a + k.k12 * c), k.k2 * a * in, k.k3 * c};
}

// lambda_s: G per unit substrate (negative only where a > a_max).
inline double substrate_loss_rate(const Reactions& k, double a, double c, double wm) {
  return (1.0 - a / k.a_max) * (k.k1 * wm + k.k11 * a + k.k12 * c);
}

// The largest per-unit loss rate of any species in the cell when every term is explicit
// (forward Euler keeps every species non-negative iff dt times it is at most 1).
double largest_loss_rate(const Reactions& k, double a, double c, double in, double wm);

}  // namespace amoeba
