#include "core/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/operators.hpp"

namespace amoeba {

const Field& Geometry::weight_bulk() const {
  if (stale(bulk_)) {
    if (bulk_.field.empty()) bulk_.field = Field(grid_);
    for (std::size_t i = 0; i < grid_.size(); ++i)
      bulk_.field[i] = std::max(phi_[i], kWeightFloor);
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

}  // namespace

void Geometry::update_gradient() const {
  if (!stale(grad_x_)) return;
  Field& gx = ensure(grad_x_.field, grid_);
  Field& gy = ensure(grad_y_.field, grid_);
  gradient(grid_, phi_, gx, gy);
  mark(grad_x_);
  mark(grad_y_);
}

const Field& Geometry::grad_x() const {
  update_gradient();
  return grad_x_.field;
}

const Field& Geometry::grad_y() const {
  update_gradient();
  return grad_y_.field;
}

const Field& Geometry::delta() const {
  if (stale(delta_)) {
    update_gradient();
    Field& d = ensure(delta_.field, grid_);
    const Field &gx = grad_x_.field, &gy = grad_y_.field;
    // sqrt, not hypot: |grad phi| <= 1/h cannot overflow, and hypot does not vectorise.
    for (std::size_t i = 0; i < grid_.size(); ++i) d[i] = std::sqrt(gx[i] * gx[i] + gy[i] * gy[i]);
    mark(delta_);
  }
  return delta_.field;
}

void Geometry::update_normal() const {
  if (!stale(normal_x_)) return;
  update_gradient();
  outward_normal(grid_, grad_x_.field, grad_y_.field, ensure(normal_x_.field, grid_),
                 ensure(normal_y_.field, grid_));
  mark(normal_x_);
  mark(normal_y_);
}

const Field& Geometry::normal_x() const {
  update_normal();
  return normal_x_.field;
}

const Field& Geometry::normal_y() const {
  update_normal();
  return normal_y_.field;
}

const Field& Geometry::kappa() const {
  if (stale(kappa_)) {
    update_normal();
    divergence(grid_, normal_x_.field, normal_y_.field, ensure(kappa_.field, grid_));
    mark(kappa_);
  }
  return kappa_.field;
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
