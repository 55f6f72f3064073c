#pragma once
// `amoeba plot chemotaxis`: a sweep over the cue steepness g (sweep/examples/chemotaxis.json)
// as one figure: the centre-of-mass paths, the angle between velocity and cue against time,
// and the deflection toward the cue and its turning time against g, measured against the run
// without a cue (g = 0), which the sweep must hold. Prints the table it draws (Markdown).
#include <filesystem>
#include <string>

namespace amoeba::sweep {

struct ChemotaxisPlotOptions {
  std::filesystem::path db;
  std::filesystem::path out;  // PNG
  double within = 30;         // degrees: aligned when the velocity stays this close to the cue
  double smooth = 20;         // s: the velocity's running average
  std::filesystem::path python = "/usr/bin/python3";  // needs matplotlib, numpy, h5py
};

// Returns an exit code. Throws InputError for a database that is no chemotaxis sweep (a
// finished point without the axis /effects/chemotaxis/g, or none at g = 0).
int plot_chemotaxis(const ChemotaxisPlotOptions& options);

}  // namespace amoeba::sweep
