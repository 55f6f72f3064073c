#pragma once
// What a run file keeps of each snapshot: the scene's `output.fields`, `output.precision` and
// `output.digits`
// (declared in scene/scene_schema.cpp, documented in schemas/run-file.md). Header only, so
// that the analysis, which must not link the engine, reads files by the same names.
#include <string>
#include <vector>

#include "core/species.hpp"
#include "io/h5.hpp"

namespace amoeba {

// Every field a snapshot can hold, in file order; vx, vy and p exist only in a run with flow.
inline const std::vector<std::string>& snapshot_field_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"phi"};
    for (auto s : kSpeciesNames) n.emplace_back(s);
    n.insert(n.end(), {"vx", "vy", "p"});
    return n;
  }();
  return names;
}

struct SnapshotLayout {
  std::vector<std::string> fields = snapshot_field_names();  // holds phi, each name once
  bool float32 = false;  // snapshot fields only: the time series and checkpoints stay float64
  int digits = -1;       // >= 0: kept to this many decimal places (lossy); -1: exact
};

// The snapshot fields a run file holds, in snapshot_field_names() order.
inline std::vector<std::string> stored_snapshot_fields(hid_t file) {
  std::vector<std::string> names;
  for (const auto& name : snapshot_field_names())
    if (h5::exists(file, "/snapshots/" + name)) names.push_back(name);
  return names;
}

}  // namespace amoeba
