#pragma once
// Conservative, interface-preserving reinitialisation of the tanh profile (Olsson & Kreiss
// 2005, with the normal-only diffusion of Olsson, Kreiss & Zahedi 2007), in pseudo-time tau:
//   d phi / d tau + div( -phi (1 - phi) n ) = div( eps_ok (grad phi . n) n ),
// n the outward normal (the compressive flux points inward, toward phi = 1), frozen at the
// start of each call. Its 1-D steady state is phi = (1 - tanh(r / (2 eps_ok))) / 2, the
// profile of the model for eps_ok = eps / 6.
//
// Why this form rather than Parameswaran & Mandal 2023: it is their scheme's conservative
// ancestor, its discretisation is fully specified here, and with n frozen and the FULL
// (grad phi . n) n on every face (cross derivative included) it keeps the phi = 1/2 contour of
// a curved interface in place (tests/engine/reinit_test.cpp). Normal-only diffusion matters:
// isotropic diffusion eps lap phi adds a curvature flux that slowly moves a curved interface;
// keeping only the along-axis part of (grad phi . n) n turns the profile into a step.
//
// Discretisation: with M = phi (1 - phi) and psi = ln(phi / (1 - phi)) we have
// grad phi = M grad psi, so the flux is F = -M n (1 + eps_ok (grad psi . n)), identical in the
// continuum. On each face M is the harmonic mean of the cells' phi (1 - phi), grad psi the full
// face gradient (normal difference plus the averaged transverse central difference) and n the mean
// of the two frozen cell normals (from grad psi too). On the tanh profile psi is linear in the
// distance, and these differences of a linear function are exact: the profile of a straight
// interface at any angle is an exact discrete steady state, and a curved one drifts only at O(h^2 /
// R^2). Evaluated on phi itself, the same fluxes leave an O(1) truncation error on the steep eps =
// 4h profile that depends on the angle to the grid and squares a circle within ~500 calls. Flux
// form on faces: integral phi is conserved to round-off.
#include "core/field.hpp"
#include "core/grid.hpp"

namespace amoeba {

class Reinitializer {
 public:
  Reinitializer(const Grid& g, double eps);

  double eps_ok() const { return eps_ok_; }
  // Largest stable pseudo-time step of the explicit update: the normal diffusion, with a face
  // mobility up to twice the cell's, needs dtau <= h^2 / (8 eps_ok).
  double max_dtau() const;
  // `steps` forward-Euler pseudo-time steps of size dtau.
  void apply(Field& phi, int steps, double dtau);

 private:
  Grid grid_;
  double eps_ok_;
  void update_psi(const Field& phi);

  Field psi_, mobility_;
  Field nx_, ny_;  // frozen cell normals; a face takes the mean of its two cells
  Field east_flux_, north_flux_;
};

}  // namespace amoeba
