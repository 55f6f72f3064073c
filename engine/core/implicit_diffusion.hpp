#pragma once
// Backward Euler for the confined diffusion: C^{n+1} = C* + dt L C^{n+1}. In q = C / w the
// system is A q = C* with A = W + dt D K, symmetric positive definite (K the weighted graph
// Laplacian of ConfinedOperator), solved by conjugate gradients preconditioned with
// S (I - dt D lap) S, S = diag(sqrt(w)), inverted exactly by FFT. The new concentration is then
// formed in flux form, C^{n+1} = C* + dt L(W q), so mass is conserved to round-off whatever the
// CG tolerance: the tolerance decides accuracy only. Convergence is judged on the residual
// weighted by 1/w (relative), so that the far field, where C is tiny, is solved as accurately.
#include <memory>

#include "core/confined_diffusion.hpp"
#include "core/fft.hpp"

namespace amoeba {

struct CgResult {
  int iterations = 0;
  double relative_residual = 0;
  bool converged = false;
};

class ImplicitConfinedDiffusion {
 public:
  ImplicitConfinedDiffusion(const Grid& g, double tolerance, int max_iterations);
  // C holds C* on entry and C^{n+1} on return.
  CgResult step(const ConfinedOperator& op, double D, double dt, Field& C);

 private:
  void precondition(double D, double dt, const Field& r, Field& z);
  void apply_A(const ConfinedOperator& op, double D, double dt, const Field& x, Field& out) const;

  Grid grid_;
  double tolerance_;
  int max_iterations_;
  std::unique_ptr<Fft2d> fft_;
  Field q_, r_, z_, p_, Ap_, sqrt_w_;
};

}  // namespace amoeba
