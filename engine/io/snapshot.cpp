#include "io/snapshot.hpp"

#include "io/h5.hpp"

namespace amoeba {

StoredSnapshot read_last_snapshot(const std::string& path) {
  auto file = h5::open_file(path, h5::Mode::read);
  const hid_t f = file.get();
  StoredSnapshot out;
  {
    auto grid = h5::open_group(f, "/grid");
    out.N = static_cast<int>(h5::read_attr_int(grid.get(), "N"));
    out.L = h5::read_attr_double(grid.get(), "L");
  }
  const hsize_t last = h5::dims(f, "/snapshots/a")[0] - 1;
  out.t = h5::read_row(f, "/snapshots/t", last)[0];
  const auto origin = h5::read_row(f, "/snapshots/origin", last);
  out.origin = {origin[0], origin[1]};
  out.phi = h5::read_row(f, "/snapshots/phi", last);
  for (int k = 0; k < kSpecies; ++k)
    out.C[k] = h5::read_row(f, "/snapshots/" + std::string(kSpeciesNames[k]), last);
  return out;
}

}  // namespace amoeba
