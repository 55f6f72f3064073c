#pragma once
// `amoeba report --db X -o DIR`: one static HTML page of a sweep, readable offline: the phase
// diagram, a table of every point, and for each simulated point a page of its plots (trajectory,
// series, VACF, kymograph, flow) and its movie. Built in a temporary folder beside DIR and
// renamed into place when complete, so DIR is never half a report. With `label`, the labelling
// page instead (label_page.hpp).
#include <filesystem>

namespace amoeba::sweep {

struct ReportOptions {
  std::filesystem::path db;
  std::filesystem::path out;  // the report folder (index.html inside)
  bool movies = true;
  // The labelling page instead (label_page.hpp): no classifier output, no computed number.
  bool label = false;
  bool show_axes = false;  // label page: show each point's profile, kC and k_sigma
  std::filesystem::path python = "/usr/bin/python3";
  int jobs = 1;  // points drawn at once
};

// Returns an exit code; throws InputError for a database or folder it cannot use.
int write_sweep_report(const ReportOptions& options);

}  // namespace amoeba::sweep
