#pragma once
// `amoeba plot rd-period`: the mean RD period of each finished point of a sweep over a late
// window of its run, against k_sigma, one series per initial profile (the paper's Fig. 5D).
#include <filesystem>
#include <optional>
#include <string>

namespace amoeba::sweep {

struct RdPeriodOptions {
  std::filesystem::path db;
  std::filesystem::path out;  // PNG
  double from = 900;          // s: the window is [from, end of run]
  std::optional<double> kC;   // only the points at this kC (default: all)
  std::string title;
  std::filesystem::path python = "/usr/bin/python3";  // needs matplotlib
};

// Returns an exit code; prints what was drawn as one JSON line on stdout. Throws InputError for a
// window no run reaches.
int plot_rd_period(const RdPeriodOptions& options);

}  // namespace amoeba::sweep
