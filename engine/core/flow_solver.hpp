#pragma once
// Incompressible low-Reynolds flow on the periodic box, solved exactly in Fourier space:
//   transient:  dv/dt = -grad p / rho + nu lap v - beta v + f, backward Euler in v,
//               v^{n+1}_hat = P [v^n_hat / dt + f_hat] / (1/dt + nu k^2 + beta);
//   stokes:     the quasi-static (Stokes-Brinkman) limit, v_hat = P f_hat / (nu k^2 + beta).
// Viscosity and drag are implicit (diagonal), so both are unconditionally stable.
//
// Discrete symbols, chosen so the spectral solve inverts exactly the finite differences used
// elsewhere: k^2 is the five-point Laplacian symbol, and the projector P = I - k k^T / |k|^2
// uses k = sin(k h) / h, the symbol of the central difference. Hence the central-difference
// divergence of v (core/operators.hpp) vanishes to round-off, and so does the divergence of the
// face velocities averaged from v (core/transport.hpp), which is the same stencil: phi and the
// species are transported by a discretely divergence-free field. A force equal to a central
// gradient is removed entirely by the pressure (balanced force).
#include <complex>
#include <vector>

#include "core/fft.hpp"
#include "core/field.hpp"
#include "core/grid.hpp"

namespace amoeba {

class FlowSolver {
 public:
  enum class Model { transient, stokes };

  // nu kinematic viscosity, beta drag coefficient (>= 0), rho density (pressure scale).
  FlowSolver(const Grid& g, Model model, double nu, double beta, double rho);

  Model model() const { return model_; }
  // Updates (vx, vy) from the force density (fx, fy) per unit mass; transient reads (vx, vy) as
  // v^n. p is the pressure of the projection: grad p / rho = (I - P)(v^n / dt + f).
  void solve(const Field& fx, const Field& fy, double dt, Field& vx, Field& vy, Field& p);

  long solves() const { return solves_; }

 private:
  // An fftw_malloc'ed spectrum, handed to the FFT plans directly (new-array execute).
  struct Spectrum {
    explicit Spectrum(std::size_t n);
    ~Spectrum();
    Spectrum(const Spectrum&) = delete;
    Spectrum& operator=(const Spectrum&) = delete;
    std::complex<double>& operator[](std::size_t m) { return data()[m]; }
    std::complex<double>* data() { return reinterpret_cast<std::complex<double>*>(raw); }
    fftw_complex* raw;
  };
  // fft_ output, unnormalised and destroying `in`, then scaled by 1 / N^2.
  void inverse(Spectrum& in, Field& out);

  Model model_;
  double nu_, beta_, rho_;
  Fft2d fft_;
  std::vector<double> kx_, ky_;  // central-difference symbols sin(k h) / h
  std::vector<double> lap_;      // -(five-point Laplacian symbol) >= 0, per spectrum index
  Spectrum fx_hat_, fy_hat_, vx_hat_, vy_hat_;  // the c2r inverses destroy them each solve
  long solves_ = 0;
};

}  // namespace amoeba
