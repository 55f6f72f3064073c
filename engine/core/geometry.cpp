#include "core/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/operators.hpp"

namespace amoeba {

const Field& Geometry::weight_bulk() const {
  if (stale(bulk_)) {
    if (bulk_.field.empty()) bulk_.field = Field(grid_);
    for (std::size_t i = 0; i < grid_.size(); ++i) bulk_.field[i] = std::max(phi_[i], kWeightFloor);
    mark(bulk_);
  }
  return bulk_.field;
}

const Field& Geometry::weight_cortex() const {
  if (stale(cortex_)) {
    if (cortex_.field.empty()) cortex_.field = Field(grid_);
    for (std::size_t i = 0; i < grid_.size(); ++i)
      cortex_.field[i] = std::max(4.0 * phi_[i] * (1.0 - phi_[i]), kWeightFloor);
    mark(cortex_);
  }
  return cortex_.field;
}

namespace {

Field& ensure(Field& f, const Grid& g) {
  if (f.empty()) f = Field(g);
  return f;
}

// One cell of grad phi, delta and n: the same expressions as gradient(), delta and
// outward_normal() separately.
inline void first_order_cell(std::size_t ix, std::size_t xw, std::size_t xe, double s, double eta2,
                             const double* __restrict c, const double* __restrict north,
                             const double* __restrict south, double* __restrict ox,
                             double* __restrict oy, double* __restrict od, double* __restrict onx,
                             double* __restrict ony) {
  const double x = s * (c[xe] - c[xw]), y = s * (north[ix] - south[ix]);
  ox[ix] = x;
  oy[ix] = y;
  // sqrt, not hypot: |grad phi| <= 1/h cannot overflow, and hypot does not vectorise.
  od[ix] = std::sqrt(x * x + y * y);
  const double inv = 1.0 / std::sqrt(x * x + y * y + eta2);
  onx[ix] = -x * inv;
  ony[ix] = -y * inv;
}

// One row; restrict parameters of a real (not inlined) function let the loop vectorise.
[[gnu::noinline]] void first_order_row(std::size_t n, double s, double eta2,
                                       const double* __restrict c, const double* __restrict north,
                                       const double* __restrict south, double* __restrict ox,
                                       double* __restrict oy, double* __restrict od,
                                       double* __restrict onx, double* __restrict ony) {
  first_order_cell(0, n - 1, n > 1 ? 1 : 0, s, eta2, c, north, south, ox, oy, od, onx, ony);
  for (std::size_t ix = 1; ix + 1 < n; ++ix)
    first_order_cell(ix, ix - 1, ix + 1, s, eta2, c, north, south, ox, oy, od, onx, ony);
  if (n > 1) first_order_cell(n - 1, n - 2, 0, s, eta2, c, north, south, ox, oy, od, onx, ony);
}

}  // namespace

void Geometry::update_first_order() const {
  if (!stale(grad_x_)) return;
  const Grid& g = grid_;
  const std::size_t n = static_cast<std::size_t>(g.N);
  const double s = 0.5 / g.h, eta2 = std::pow(kNormalEta / g.h, 2);
  Field& gx = ensure(grad_x_.field, g);
  Field& gy = ensure(grad_y_.field, g);
  Field& d = ensure(delta_.field, g);
  Field& nx = ensure(normal_x_.field, g);
  Field& ny = ensure(normal_y_.field, g);
  for (int iy = 0; iy < g.N; ++iy) {
    const std::size_t row = n * iy;
    first_order_row(n, s, eta2, phi_.data() + row, phi_.data() + n * g.wrap(iy + 1),
                    phi_.data() + n * g.wrap(iy - 1), gx.data() + row, gy.data() + row,
                    d.data() + row, nx.data() + row, ny.data() + row);
  }
  for (Cached* q : {&grad_x_, &grad_y_, &delta_, &normal_x_, &normal_y_}) mark(*q);
}

const Field& Geometry::grad_x() const {
  update_first_order();
  return grad_x_.field;
}

const Field& Geometry::grad_y() const {
  update_first_order();
  return grad_y_.field;
}

const Field& Geometry::delta() const {
  update_first_order();
  return delta_.field;
}

const Field& Geometry::normal_x() const {
  update_first_order();
  return normal_x_.field;
}

const Field& Geometry::normal_y() const {
  update_first_order();
  return normal_y_.field;
}

const Field& Geometry::kappa() const {
  if (stale(kappa_)) {
    update_first_order();
    divergence(grid_, normal_x_.field, normal_y_.field, ensure(kappa_.field, grid_));
    mark(kappa_);
  }
  return kappa_.field;
}

void set_normal_force(const Geometry& geometry, const Field& c, double uniform, Field& fx,
                      Field& fy) {
  const std::size_t n = c.size();
  const double* __restrict gx = geometry.grad_x().data();
  const double* __restrict gy = geometry.grad_y().data();
  const double* __restrict ci = c.data();
  double* __restrict ox = fx.data();
  double* __restrict oy = fy.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double m = ci[i] + uniform;
    ox[i] = -m * gx[i];
    oy[i] = -m * gy[i];
  }
}

void outward_normal(const Grid& g, const Field& gx, const Field& gy, Field& nx, Field& ny) {
  const double eta2 = std::pow(Geometry::kNormalEta / g.h, 2);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double inv = 1.0 / std::sqrt(gx[i] * gx[i] + gy[i] * gy[i] + eta2);
    nx[i] = -gx[i] * inv;
    ny[i] = -gy[i] * inv;
  }
}

double Geometry::area() const {
  if (area_version_ != version_) {
    area_ = integral(phi_, grid_);
    area_version_ = version_;
    ++recomputations_;
  }
  return area_;
}

}  // namespace amoeba
