#pragma once
// Geometry derived from phi, computed lazily and cached against phi's version: a frozen cell
// computes each quantity once; a moving cell recomputes only after phi changed.
#include <cstddef>
#include <cstdint>

#include "core/field.hpp"
#include "core/grid.hpp"
#include "core/species.hpp"

namespace amoeba {

class Geometry {
 public:
  // Weights never drop below this floor, so q = C / w never divides by zero.
  static constexpr double kWeightFloor = 1e-10;

  Geometry(const Grid& g, const Field& phi) : grid_(g), phi_(phi) {}

  void phi_changed() { ++version_; }
  std::uint64_t version() const { return version_; }

  // Bulk weight w_b = max(phi, floor) (substrate, inhibitor).
  const Field& weight_bulk() const;
  // Cortex weight w_m = max(4 phi (1 - phi), floor): equals delta * 2 eps / 3 on the tanh
  // profile and stays smooth in the tails after reinitialisation (|grad phi| does not).
  const Field& weight_cortex() const;
  const Field& weight(Confinement c) const {
    return c == Confinement::cortex ? weight_cortex() : weight_bulk();
  }
  // grad phi, central differences (the discrete gradient the flow projection removes, so a
  // force proportional to grad phi with a uniform factor is balanced by pressure exactly).
  const Field& grad_x() const;
  const Field& grad_y() const;
  // delta = |grad phi|, central differences.
  const Field& delta() const;
  // Outward normal n = -grad phi / |grad phi|, regularised: |grad phi| is replaced by
  // sqrt(|grad phi|^2 + eta^2) with eta = kNormalEta / h, so n fades to zero far from the
  // interface (where phi is flat to round-off) instead of amplifying noise.
  const Field& normal_x() const;
  const Field& normal_y() const;
  // Curvature kappa = div n, positive on a circle: central divergence of the cell normals.
  // Both components of n then carry the same truncation error (which cancels in the
  // direction); a compact face normal mixes a one-cell and a two-cell difference and is about
  // ten times less accurate on the eps = 4h profile.
  const Field& kappa() const;
  double area() const;  // integral of phi

  static constexpr double kNormalEta = 1e-9;

  // How many times any quantity was (re)computed: a frozen scene must stay at one per quantity.
  long recomputations() const { return recomputations_; }

 private:
  struct Cached {
    Field field;
    std::uint64_t version = ~std::uint64_t{0};
  };
  bool stale(const Cached& c) const { return c.version != version_; }
  void mark(Cached& c) const {
    c.version = version_;
    ++recomputations_;
  }

  const Grid& grid_;
  const Field& phi_;
  std::uint64_t version_ = 0;
  // grad phi, delta and the normal in one pass (all are asked for on a moving step).
  void update_first_order() const;

  mutable Cached bulk_, cortex_, delta_, grad_x_, grad_y_, normal_x_, normal_y_, kappa_;
  mutable double area_ = 0;
  mutable std::uint64_t area_version_ = ~std::uint64_t{0};
  mutable long recomputations_ = 0;
};

// Normal interface forces of magnitude c, outward for c > 0: with the paper's delta =
// |grad phi|, c n delta = -c grad phi exactly (no regularisation), so the normal forces are
// multiples of the same central gradient the flow projection removes.
// f = -(c(i) + uniform) grad phi = (c + uniform) n delta, overwriting f: the summed normal
// forces of several effects in one pass (Schedule::normal_force).
void set_normal_force(const Geometry& geometry, const Field& c, double uniform, Field& fx,
                      Field& fy);

// n = -(gx, gy) / sqrt(gx^2 + gy^2 + eta^2), eta = Geometry::kNormalEta / h, for every cell.
void outward_normal(const Grid& g, const Field& gx, const Field& gy, Field& nx, Field& ny);

}  // namespace amoeba
