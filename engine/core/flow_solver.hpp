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
//
// The periodic images. A Brinkman point force is screened only in its vortical part; its
// pressure-driven part decays as a 2-D source dipole, 1 / r^2, so the images of a cell that
// pushes the fluid with a net force F change its flow by O(1 / L^2): on the square lattice of
// images that part is a uniform flow F / (2 beta L^2) (tested), which overstates the flow at a
// polarised cell in the 16 um box by half. Two remedies, which combine:
// - unbounded mean: the k = 0 mode of the force taken at half, the angular mean of the
//   projector as k -> 0 (the periodic solve takes it unprojected, whole), removes that uniform
//   flow exactly (for the Stokes and the transient model alike); what remains of the images is
//   screened, ~ exp(-L / sqrt(nu / beta)), with a 1 / L^4 remainder. A uniform flow is
//   divergence-free: the discrete properties above are kept. (The Nyquist modes, whose central
//   symbol is zero too, stay unprojected as before: they carry no net force.)
// - padding (stokes only): the box's force placed in a periodic box `padding` times as wide (the
//   rest force-free) and the flow solved there; the box takes the inner block of the velocity
//   and pressure, so the images are `padding` boxes away, for the cost of that box's FFTs. The
//   inner velocity is not periodic on the box: at its edges (far from the cell, where every
//   field is ~0) its central divergence is not zero.
#include <complex>
#include <vector>

#include "core/fft.hpp"
#include "core/field.hpp"
#include "core/grid.hpp"

namespace amoeba {

// How the solve treats the periodic images (above).
struct FlowImages {
  // The width of the fluid's box in boxes (> 1 needs the stokes model: the transient velocity
  // outside the box would be state that no checkpoint keeps).
  int padding = 1;
  bool unbounded_mean = false;
};

class FlowSolver {
 public:
  enum class Model { transient, stokes };

  // nu kinematic viscosity, beta drag coefficient (>= 0), rho density (pressure scale).
  FlowSolver(const Grid& g, Model model, double nu, double beta, double rho,
             FlowImages images = {});

  Model model() const { return model_; }
  // Updates (vx, vy) from the force density (fx, fy) per unit mass; transient reads (vx, vy) as
  // v^n. p is the pressure of the projection: grad p / rho = (I - P)(v^n / dt + f).
  void solve(const Field& fx, const Field& fy, double dt, Field& vx, Field& vy, Field& p);

  long solves() const { return solves_; }
  int padding() const { return images_.padding; }
  bool unbounded_mean() const { return images_.unbounded_mean; }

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

  // solve() on fields of the fluid's box.
  void solve_fluid(const Field& fx, const Field& fy, double dt, Field& vx, Field& vy, Field& p);
  // The box's block of a padded field, and back (the rest of the padded force stays zero).
  void to_padded(const Field& in, Field& out) const;
  void from_padded(const Field& in, Field& out) const;

  Model model_;
  double nu_, beta_, rho_;
  Grid box_;
  FlowImages images_;
  Fft2d fft_;                                        // on the fluid's box: box_ when padding_ is 1
  Field fx_pad_, fy_pad_, vx_pad_, vy_pad_, p_pad_;  // empty without padding
  std::vector<double> kx_, ky_;                      // central-difference symbols sin(k h) / h
  std::vector<double> lap_;  // -(five-point Laplacian symbol) >= 0, per spectrum index
  Spectrum fx_hat_, fy_hat_, vx_hat_, vy_hat_;  // the c2r inverses destroy them each solve
  long solves_ = 0;
};

}  // namespace amoeba
