#pragma once
// `amoeba plot phase-diagram`: the database's points handed to the embedded matplotlib script.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace amoeba::sweep {

struct PlotOptions {
  std::filesystem::path db;
  std::filesystem::path out;  // PNG
  std::string title;
  std::filesystem::path python = "/usr/bin/python3";  // needs matplotlib
  bool print_legend = true;  // the legend entries (with counts) as one JSON line on stdout
};

// Returns an exit code; the script's stderr is shown if it fails. `facts`, if given, gets what
// the script reports (legend, counts, each point's marker in the picture's pixels: "markers").
int plot_phase_diagram(const PlotOptions& options, nlohmann::json* facts = nullptr);

}  // namespace amoeba::sweep
