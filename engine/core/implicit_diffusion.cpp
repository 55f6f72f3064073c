#include "core/implicit_diffusion.hpp"

#include <cmath>

namespace amoeba {

ImplicitConfinedDiffusion::ImplicitConfinedDiffusion(const Grid& g, double tolerance,
                                                     int max_iterations)
    : grid_(g),
      tolerance_(tolerance),
      max_iterations_(max_iterations),
      fft_(std::make_unique<Fft2d>(g)),
      q_(g),
      r_(g),
      z_(g),
      p_(g),
      Ap_(g),
      inv_sqrt_w_(g),
      diag_w_(g),
      b_(g),
      inverse_symbol_(fft_->spectrum_size()) {}

double ImplicitConfinedDiffusion::precondition(const Field& r, Field& z) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) z[i] = r[i] * inv_sqrt_w_[i];
  fft_->forward(z);
  auto* spec = fft_->spectrum();
  for (std::size_t m = 0; m < inverse_symbol_.size(); ++m) spec[m] *= inverse_symbol_[m];
  fft_->inverse(z);
  double rz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    z[i] *= inv_sqrt_w_[i];
    rz += r[i] * z[i];
  }
  return rz;
}

CgResult ImplicitConfinedDiffusion::step(const ConfinedOperator& op, double D, double dt, Field& C,
                                         LinearSink* sink) {
  const Field& w = op.weight();
  const Field& inv_w = op.inv_weight();
  for (std::size_t i = 0; i < C.size(); ++i) {
    const double damping = sink ? 1.0 + dt * sink->rate[i] : 1.0;
    diag_w_[i] = w[i] * damping;
    inv_sqrt_w_[i] = 1.0 / std::sqrt(diag_w_[i]);
    b_[i] = sink ? C[i] + dt * sink->source[i] : C[i];
    // Warm start from the explicit state q* = C* / w: where a sink is balanced by diffusion (the
    // inhibitor in a patch) the new state is close to it.
    q_[i] = C[i] * inv_w[i];
  }
  const std::size_t n = C.size();
  const auto& lap = fft_->laplacian_symbols();
  for (std::size_t m = 0; m < lap.size(); ++m) inverse_symbol_[m] = 1.0 / (1.0 - dt * D * lap[m]);
  op.apply_shifted(q_, diag_w_, -dt * D, Ap_);
  double b2 = 0, r2 = 0;  // squared norms weighted by 1/w
  for (std::size_t i = 0; i < n; ++i) {
    r_[i] = b_[i] - Ap_[i];
    b2 += b_[i] * b_[i] * inv_w[i];
    r2 += r_[i] * r_[i] * inv_w[i];
  }
  const double goal = tolerance_ * tolerance_ * b2;
  CgResult result;
  if (b2 == 0 || r2 <= goal) {
    result.converged = true;
  } else {
    double rz = precondition(r_, z_);
    p_ = z_;
    while (result.iterations < max_iterations_) {
      const double alpha = rz / op.apply_shifted(p_, diag_w_, -dt * D, Ap_);
      r2 = 0;
      for (std::size_t i = 0; i < n; ++i) {
        q_[i] += alpha * p_[i];
        r_[i] -= alpha * Ap_[i];
        r2 += r_[i] * r_[i] * inv_w[i];
      }
      ++result.iterations;
      if (r2 <= goal) {
        result.converged = true;
        break;
      }
      const double rz_new = precondition(r_, z_);
      const double beta = rz_new / rz;
      rz = rz_new;
      for (std::size_t i = 0; i < n; ++i) p_[i] = z_[i] + beta * p_[i];
    }
  }
  const double r_norm = std::sqrt(r2), b_norm = std::sqrt(b2);
  result.relative_residual = b_norm > 0 ? r_norm / b_norm : 0;
  // Flux form: C^{n+1} = C* + dt (source - rate W q) + dt D L q, conservative to round-off.
  if (sink) {
    for (std::size_t i = 0; i < C.size(); ++i) {
      sink->flux[i] = sink->rate[i] * w[i] * q_[i];
      C[i] += dt * (sink->source[i] - sink->flux[i]);
    }
    sink->solved = true;
  }
  op.add_apply_q(q_, dt * D, C);
  return result;
}

}  // namespace amoeba
