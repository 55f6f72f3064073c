#pragma once
// Backward Euler for the confined diffusion: C^{n+1} = C* + dt L C^{n+1}. In q = C / w the
// system is A q = C* with A = W + dt D K, symmetric positive definite (K the weighted graph
// Laplacian of ConfinedOperator), solved by conjugate gradients preconditioned with
// S (I - dt D lap) S, S = diag(sqrt(w)), inverted exactly by FFT. The new concentration is then
// formed in flux form, C^{n+1} = C* + dt L(W q), so mass is conserved to round-off whatever the
// CG tolerance: the tolerance decides accuracy only. Convergence is judged on the residual
// weighted by 1/w (relative), so that the far field, where C is tiny, is solved as accurately.
//
// With a linear sink (core/linear_sink.hpp: -rate C + source, the IMEX integrator's stiff
// reaction losses) the same solve takes it implicitly: A = W (1 + dt rate) + dt D K, right-hand
// side C* + dt source, still symmetric positive definite. The preconditioner then scales by
// sqrt(w (1 + dt rate)), so that it stays close to A where the sink dominates (a patch, dt rate
// up to ~50) as where diffusion does. The realised loss rate W q is left in sink.flux and the new
// C formed as C* + dt (source - flux) + dt D K q: conservative to round-off again.
#include <memory>
#include <vector>

#include "core/linear_sink.hpp"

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
  // C holds C* on entry and C^{n+1} on return. `sink` may be null (pure diffusion).
  CgResult step(const ConfinedOperator& op, double D, double dt, Field& C,
                LinearSink* sink = nullptr);

 private:
  // z = M^-1 r; returns r . z.
  double precondition(const Field& r, Field& z);

  Grid grid_;
  double tolerance_;
  int max_iterations_;
  std::unique_ptr<Fft2d> fft_;
  Field q_, r_, z_, p_, Ap_, inv_sqrt_w_, diag_w_, b_;  // diag_w_ = w (1 + dt rate)
  std::vector<double> inverse_symbol_;                  // 1 / (1 - dt D lap(k)), per step
};

}  // namespace amoeba
