// The `amoeba analyze` subcommand: one run file in, one JSON document on stdout.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "analysis/analyze.hpp"
#include "analysis/cli.hpp"
#include "analysis/labelled_set.hpp"
#include "cli/command_line.hpp"
#include "cli/guarded.hpp"
#include "io/h5.hpp"

namespace amoeba {
namespace {

constexpr const char* kDescription =
    "amoeba analyze RUN.h5 [--window SECONDS] [--until T] [--series-out SERIES.h5]\n\n"
    "Classifies the motility of a run over the last SECONDS of simulated time (up to T, if\n"
    "given) and prints the result as JSON on stdout. --series-out also writes what the classifier "
    "read (times,\n"
    "centre, cortex patch; a few kB) for `amoeba classifier-check`.";

// The series and where it came from, written beside and renamed in: never a partial file.
void write_series(const std::string& out, const std::string& run,
                  const analysis::AnalysisResult& r) {
  nlohmann::json about{{"run", std::filesystem::path(run).filename().string()},
                       {"window", {r.t0, r.t1}},
                       {"classifier_version", analysis::kClassifierVersion}};
  const h5::Handle file = h5::open_file(run, h5::Mode::read);
  if (h5::has_attr(file.get(), "scene")) {
    const auto scene =
        nlohmann::json::parse(h5::read_attr_string(file.get(), "scene"), nullptr, false);
    if (scene.is_object()) {
      for (const char* key : {"preset", "seed"})
        if (scene.contains(key)) about[key] = scene[key];
      if (scene.contains("mechanics")) about["mechanics"] = scene["mechanics"];
      if (scene.contains("initial")) about["initial"] = scene["initial"];
      if (scene.contains("domain")) about["domain"] = scene["domain"];
    }
  }
  const std::string tmp = out + ".partial";
  try {
    analysis::write_classifier_series(tmp, r.series, about);
    std::filesystem::rename(tmp, out);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

int run_analyze(int argc, char** argv) {
  analysis::Thresholds th;
  std::string path;
  CLI::App app(kDescription, "amoeba analyze");
  app.add_option("run", path, "the run file (schemas/run-file.md)")
      ->required()
      ->type_name("RUN.h5");
  app.add_option("--window", th.window,
                 "seconds of simulated time at the end of the run (the whole run if shorter)")
      ->type_name("SECONDS")
      ->capture_default_str()
      ->check(positive_seconds());
  app.add_option("--until", th.until,
                 "ignore snapshots after this simulated time: the class the run had at T")
      ->type_name("T")
      ->check(positive_seconds());
  std::string series_out;
  app.add_option("--series-out", series_out, "also write the classifier's input series here")
      ->type_name("SERIES.h5");
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  // A run file HDF5 cannot read is bad input like a run file that holds the wrong things.
  return guarded<h5::Error>(
      "amoeba analyze: " + path,
      [&] {
        const analysis::AnalysisResult r = analysis::analyze_run(path, th);
        if (!series_out.empty()) write_series(series_out, path, r);
        std::cout << r.to_json().dump(2) << '\n';
        return kExitOk;
      },
      "amoeba analyze: " + path + ": ");
}

constexpr const char* kCheckDescription =
    "amoeba classifier-check DIR\n\n"
    "Classifies every run of a labelled set (DIR/labels.json: classifier series with the class\n"
    "a person gave each and why; tests/analysis/labelled is the shipped one) and prints the\n"
    "agreement, the confusion table and every disagreement as Markdown.";

int run_classifier_check(int argc, char** argv) {
  std::string dir;
  CLI::App app(kCheckDescription, "amoeba classifier-check");
  app.add_option("dir", dir, "the labelled set")->required()->type_name("DIR");
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  return guarded(
      "amoeba classifier-check",
      [&] {
        const auto check = analysis::check_labelled_set(dir);
        std::cout << "Classifier version " << analysis::kClassifierVersion << ".\n\n"
                  << check.markdown() << "\n### The two readings of the stationary definition\n\n"
                  << check.readings_markdown();
        return kExitOk;
      },
      "amoeba classifier-check: ");
}

}  // namespace

std::vector<Command> analysis_commands() {
  return {
      {"analyze", "classify the motility of a run file (JSON on stdout)", run_analyze},
      {"classifier-check", "the classifier against a labelled set of runs", run_classifier_check}};
}

}  // namespace amoeba
