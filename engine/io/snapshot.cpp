#include "io/snapshot.hpp"

#include <algorithm>

#include "input/format.hpp"
#include "io/h5.hpp"
#include "io/snapshot_layout.hpp"

namespace amoeba {

const std::vector<std::string>& start_field_names() {
  // phi and the four species: the head of every snapshot's field list.
  static const std::vector<std::string> names(snapshot_field_names().begin(),
                                              snapshot_field_names().begin() + 1 + kSpecies);
  return names;
}

std::string start_fields_missing(hid_t file) {
  const std::vector<std::string>& needed = start_field_names();
  const std::vector<std::string> kept = stored_snapshot_fields(file);
  for (const auto& name : needed)
    if (std::find(kept.begin(), kept.end(), name) == kept.end())
      return "has no snapshots of " + name + " (a start needs " + format_list(needed) +
             "; the run kept output.fields " + (kept.empty() ? "none" : format_list(kept)) + ")";
  return "";
}

StoredSnapshot read_last_snapshot(const std::string& path) {
  auto file = h5::open_file(path, h5::Mode::read);
  const hid_t f = file.get();
  if (const std::string missing = start_fields_missing(f); !missing.empty())
    throw h5::Error(path + " " + missing);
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
