#pragma once
// The last snapshot of a run file (schemas/run-file.md) or of a stored profile, as written: the
// one reader of snapshots on the engine side (initial states, `amoeba profiles make`).
#include <hdf5.h>

#include <array>
#include <string>
#include <vector>

#include "core/species.hpp"

namespace amoeba {

struct StoredSnapshot {
  int N = 0;  // the grid it was written on
  double L = 0;
  double t = 0;
  std::array<double, 2> origin{0, 0};
  std::vector<double> phi;                      // N * N, row-major [iy][ix]
  std::array<std::vector<double>, kSpecies> C;  // kSpeciesNames order
};

// Throws h5::Error when the file lacks a dataset or attribute.
StoredSnapshot read_last_snapshot(const std::string& path);

// The fields a start from a run file reads: phi and every species.
const std::vector<std::string>& start_field_names();

// Empty when the snapshots of an open run file can start a run; else why not, as a phrase
// ("has no snapshots of c (...)"): a start needs phi and every species, which a run that kept
// fewer output.fields lacks.
std::string start_fields_missing(hid_t file);

}  // namespace amoeba
