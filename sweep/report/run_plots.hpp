#pragma once
// Pictures of one run file (`amoeba plot KIND RUN.h5 -o OUT`, `amoeba render RUN.h5 -o MOVIE`):
// the run is checked by the analysis reader, the embedded script (sweep/report/plot_run.py) draws
// it into a temporary name beside OUT, and only a finished picture is renamed into place.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace amoeba::sweep {

// The plots of one run, in the order a report shows them.
const std::vector<std::string>& run_plot_kinds();  // trajectory, series, vacf, kymograph, flow

struct RunPlotOptions {
  std::string kind;            // one of run_plot_kinds(), or "movie"
  std::filesystem::path run;   // run.h5
  std::filesystem::path out;   // .png; a movie .mp4 (needs ffmpeg) or .gif
  std::optional<double> time;  // flow: the snapshot nearest this time (default: the last)
  double fps = 10;             // movie frames per second
  std::string title;
  std::filesystem::path python = "/usr/bin/python3";  // needs matplotlib, numpy, h5py
};

// What was drawn (the script's facts: axis ranges, counts), for callers and tests. Throws
// InputError for a run, kind or output the picture cannot be made from, std::runtime_error when
// drawing fails.
nlohmann::json plot_run(const RunPlotOptions& options);

// Several pictures of one run drawn by one Python process, with one analysis for the plots that
// need it (vacf, timeline): what the report draws for each point, an interpreter start and a read
// of the run for all of them instead of one each. `options` gives the run and what the pictures
// share (time, fps, title, python); its kind and out are not used.
struct Picture {
  std::string kind;           // one of run_plot_kinds(), or "movie"
  std::filesystem::path out;  // as RunPlotOptions::out
};
struct PictureOutcome {
  enum class Status { drawn, refused, failed } status = Status::failed;
  std::string error;     // refused: the input it cannot be made from; failed: what went wrong
  nlohmann::json facts;  // drawn: what the script reports
};
// One outcome per picture, in order; a picture that cannot be made does not stop the others.
std::vector<PictureOutcome> plot_run_pictures(const RunPlotOptions& options,
                                              const std::vector<Picture>& pictures);

}  // namespace amoeba::sweep
