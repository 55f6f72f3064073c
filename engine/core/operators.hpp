#pragma once
// Periodic finite-difference operators, second order. Face convention: the east face of cell
// (ix, iy) lies between ix and ix+1, the north face between iy and iy+1; a face field is stored
// at the index of the cell to its west / south.
#include "core/field.hpp"
#include "core/grid.hpp"

namespace amoeba {

// Calls cell(ix, xw, xe) for every column of a row with its periodic x neighbours: the
// interior with plain offsets (a contiguous loop the compiler can vectorise), the two end
// columns wrapped. Row neighbours are the caller's row pointers.
template <class Cell>
inline void for_each_in_row(int N, Cell&& cell) {
  cell(0, N - 1, N > 1 ? 1 : 0);
  for (int ix = 1; ix < N - 1; ++ix) cell(ix, ix - 1, ix + 1);
  if (N > 1) cell(N - 1, N - 2, 0);
}

// Central differences: (f[i+1] - f[i-1]) / 2h.
void gradient(const Grid& g, const Field& f, Field& fx, Field& fy);
// Central-difference divergence of a cell-centred vector field.
void divergence(const Grid& g, const Field& vx, const Field& vy, Field& out);
// Five-point Laplacian.
void laplacian(const Grid& g, const Field& f, Field& out);
// Face-normal gradients: (f[i+1] - f[i]) / h on east faces, likewise on north faces.
void face_gradient(const Grid& g, const Field& f, Field& east, Field& north);
// out += scale * (-(div of the face fluxes)): the conservative update of a flux form, so that
// the sum of out over the box changes by exactly zero (up to round-off).
void add_flux_convergence(const Grid& g, const Field& east, const Field& north, double scale,
                          Field& out);

}  // namespace amoeba
