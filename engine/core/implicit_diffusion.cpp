#include "core/implicit_diffusion.hpp"

#include <cmath>

namespace amoeba {
namespace {

double dot(const Field& a, const Field& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Residual norm weighted by 1/w: a residual in the nearly empty far field counts relative to
// the tiny concentrations there, so that convergence also means C^{n+1} >= 0 there.
double weighted_norm(const Field& r, const Field& inv_w) {
  double s = 0;
  for (std::size_t i = 0; i < r.size(); ++i) s += r[i] * r[i] * inv_w[i];
  return std::sqrt(s);
}

}  // namespace

ImplicitConfinedDiffusion::ImplicitConfinedDiffusion(const Grid& g, double tolerance,
                                                     int max_iterations)
    : grid_(g),
      tolerance_(tolerance),
      max_iterations_(max_iterations),
      fft_(std::make_unique<Fft2d>(g)),
      q_(g), r_(g), z_(g), p_(g), Ap_(g), sqrt_w_(g) {}

void ImplicitConfinedDiffusion::apply_A(const ConfinedOperator& op, double D, double dt,
                                        const Field& x, Field& out) const {
  const Field& w = op.weight();
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = w[i] * x[i];
  op.add_apply_q(x, -dt * D, out);  // W x + dt D K x  (add_apply_q adds -K)
}

void ImplicitConfinedDiffusion::precondition(double D, double dt, const Field& r, Field& z) {
  for (std::size_t i = 0; i < r.size(); ++i) z[i] = r[i] / sqrt_w_[i];
  fft_->forward(z);
  auto* spec = fft_->spectrum();
  const auto& lap = fft_->laplacian_symbols();
  for (std::size_t m = 0; m < lap.size(); ++m) spec[m] /= 1.0 - dt * D * lap[m];
  fft_->inverse(z);
  for (std::size_t i = 0; i < r.size(); ++i) z[i] /= sqrt_w_[i];
}

CgResult ImplicitConfinedDiffusion::step(const ConfinedOperator& op, double D, double dt,
                                         Field& C) {
  const Field& w = op.weight();
  const Field& inv_w = op.inv_weight();
  for (std::size_t i = 0; i < C.size(); ++i) sqrt_w_[i] = std::sqrt(w[i]);
  // Warm start from the explicit state q* = C* / w.
  for (std::size_t i = 0; i < C.size(); ++i) q_[i] = C[i] * inv_w[i];
  apply_A(op, D, dt, q_, Ap_);
  for (std::size_t i = 0; i < C.size(); ++i) r_[i] = C[i] - Ap_[i];
  const double b_norm = weighted_norm(C, inv_w);
  CgResult result;
  double r_norm = weighted_norm(r_, inv_w);
  if (b_norm == 0 || r_norm <= tolerance_ * b_norm) {
    result.converged = true;
  } else {
    precondition(D, dt, r_, z_);
    p_ = z_;
    double rz = dot(r_, z_);
    while (result.iterations < max_iterations_) {
      apply_A(op, D, dt, p_, Ap_);
      const double alpha = rz / dot(p_, Ap_);
      for (std::size_t i = 0; i < C.size(); ++i) {
        q_[i] += alpha * p_[i];
        r_[i] -= alpha * Ap_[i];
      }
      ++result.iterations;
      r_norm = weighted_norm(r_, inv_w);
      if (r_norm <= tolerance_ * b_norm) {
        result.converged = true;
        break;
      }
      precondition(D, dt, r_, z_);
      const double rz_new = dot(r_, z_);
      const double beta = rz_new / rz;
      rz = rz_new;
      for (std::size_t i = 0; i < C.size(); ++i) p_[i] = z_[i] + beta * p_[i];
    }
  }
  result.relative_residual = b_norm > 0 ? r_norm / b_norm : 0;
  // Flux form: C^{n+1} = C* + dt D L q, conservative to round-off.
  op.add_apply_q(q_, dt * D, C);
  return result;
}

}  // namespace amoeba
