#pragma once
// The last snapshot of a run file (schemas/run-file.md) or of a stored profile, as written: the
// one reader of snapshots on the engine side (initial states, `amoeba profiles make`).
#include <array>
#include <string>
#include <vector>

#include "core/species.hpp"

namespace amoeba {

struct StoredSnapshot {
  int N = 0;     // the grid it was written on
  double L = 0;
  double t = 0;
  std::array<double, 2> origin{0, 0};
  std::vector<double> phi;                          // N * N, row-major [iy][ix]
  std::array<std::vector<double>, kSpecies> C;      // kSpeciesNames order
};

// Throws h5::Error when the file lacks a dataset or attribute.
StoredSnapshot read_last_snapshot(const std::string& path);

}  // namespace amoeba
