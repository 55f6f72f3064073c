#include "core/operators.hpp"

namespace amoeba {
namespace {

// Visits every cell with its periodic neighbours (east, west, north, south).
template <class Kernel>
void for_each_cell(const Grid& g, Kernel&& kernel) {
  for (int iy = 0; iy < g.N; ++iy) {
    const int yn = g.wrap(iy + 1), ys = g.wrap(iy - 1);
    for (int ix = 0; ix < g.N; ++ix) kernel(ix, iy, g.wrap(ix + 1), g.wrap(ix - 1), yn, ys);
  }
}

}  // namespace

void gradient(const Grid& g, const Field& f, Field& fx, Field& fy) {
  const double s = 0.5 / g.h;
  for_each_cell(g, [&](int ix, int iy, int xe, int xw, int yn, int ys) {
    fx.at(ix, iy) = s * (f.at(xe, iy) - f.at(xw, iy));
    fy.at(ix, iy) = s * (f.at(ix, yn) - f.at(ix, ys));
  });
}

void divergence(const Grid& g, const Field& vx, const Field& vy, Field& out) {
  const double s = 0.5 / g.h;
  for_each_cell(g, [&](int ix, int iy, int xe, int xw, int yn, int ys) {
    out.at(ix, iy) = s * (vx.at(xe, iy) - vx.at(xw, iy) + vy.at(ix, yn) - vy.at(ix, ys));
  });
}

void laplacian(const Grid& g, const Field& f, Field& out) {
  const double s = 1.0 / (g.h * g.h);
  for_each_cell(g, [&](int ix, int iy, int xe, int xw, int yn, int ys) {
    out.at(ix, iy) =
        s * (f.at(xe, iy) + f.at(xw, iy) + f.at(ix, yn) + f.at(ix, ys) - 4.0 * f.at(ix, iy));
  });
}

void face_gradient(const Grid& g, const Field& f, Field& east, Field& north) {
  const double s = 1.0 / g.h;
  for_each_cell(g, [&](int ix, int iy, int xe, int, int yn, int) {
    east.at(ix, iy) = s * (f.at(xe, iy) - f.at(ix, iy));
    north.at(ix, iy) = s * (f.at(ix, yn) - f.at(ix, iy));
  });
}

void add_flux_convergence(const Grid& g, const Field& east, const Field& north, double scale,
                          Field& out) {
  const double s = scale / g.h;
  for_each_cell(g, [&](int ix, int iy, int, int xw, int, int ys) {
    out.at(ix, iy) -= s * (east.at(ix, iy) - east.at(xw, iy) + north.at(ix, iy) - north.at(ix, ys));
  });
}

}  // namespace amoeba
