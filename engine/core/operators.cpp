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

// A central difference of `along_x` in x and of `along_y` in y, row by row: the kernel gets the
// row index, row iy of along_x and rows iy +- 1 of along_y. Gradient and divergence are on every
// moving step's path: row pointers, no wrap per access.
template <class RowKernel>
void for_each_central_row(const Grid& g, const Field& along_x, const Field& along_y,
                          RowKernel&& kernel) {
  const std::size_t n = static_cast<std::size_t>(g.N);
  for (int iy = 0; iy < g.N; ++iy)
    kernel(n * iy, along_x.data() + n * iy, along_y.data() + n * g.wrap(iy + 1),
           along_y.data() + n * g.wrap(iy - 1));
}

}  // namespace

void gradient(const Grid& g, const Field& f, Field& fx, Field& fy) {
  const double s = 0.5 / g.h;
  for_each_central_row(g, f, f,
                       [&](std::size_t row, const double* __restrict c,
                           const double* __restrict north, const double* __restrict south) {
                         double* __restrict ox = fx.data() + row;
                         double* __restrict oy = fy.data() + row;
                         for_each_in_row(g.N, [&](int ix, int xw, int xe) {
                           ox[ix] = s * (c[xe] - c[xw]);
                           oy[ix] = s * (north[ix] - south[ix]);
                         });
                       });
}

void divergence(const Grid& g, const Field& vx, const Field& vy, Field& out) {
  const double s = 0.5 / g.h;
  for_each_central_row(g, vx, vy,
                       [&](std::size_t row, const double* __restrict x,
                           const double* __restrict north, const double* __restrict south) {
                         double* __restrict o = out.data() + row;
                         for_each_in_row(g.N, [&](int ix, int xw, int xe) {
                           o[ix] = s * (x[xe] - x[xw] + north[ix] - south[ix]);
                         });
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
