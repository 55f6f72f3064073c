// `amoeba bench accuracy`: what accuracy costs in time. Runs the validation scenes under each
// ladder of numerical choices (sweep/accuracy_cases.hpp), keeps every finished case in the runs
// folder (an interrupted study continues), and writes the report and its figures.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "amoeba/version.hpp"
#include "app/command.hpp"
#include "input/json_parse.hpp"
#include "scene/preset.hpp"
#include "sweep/accuracy_report.hpp"
#include "sweep/accuracy_runner.hpp"
#include "sweep/plan.hpp"
#include "sweep/pool.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;

constexpr const char* kBenchHelp =
    "usage: amoeba bench accuracy [--quick] [--out REPORT.md] [--runs DIR] [--jobs J]\n"
    "                             [--report-only] [--keep-runs]\n\n"
    "Runs the accuracy study: a validation set of scenes (frozen-cell RD profiles and motile\n"
    "cells of every class) under ladders of numerical choices (presets, tolerance, grid at\n"
    "fixed eps and at fixed eps/h, box size, reinitialisation, flow model, time integration,\n"
    "run length), each against its finest rung, and writes REPORT.md (default\n"
    "results/accuracy-cost.md) with REPORT.png (error against CPU seconds per simulated\n"
    "second) and REPORT-scaling.png (cost against N). Cases run as `amoeba run` processes, J\n"
    "at a time (default 2), into DIR (default REPORT.runs beside the report); a finished case\n"
    "is kept there, so an interrupted study continues and --report-only re-writes the report\n"
    "from what finished. --quick: a tiny study (N = 32, 16 s runs) for checking the command.\n"
    "Costs are CPU seconds of the engine process (wall time on an idle core).\n";

int bad(const std::string& what) {
  std::fprintf(stderr, "amoeba bench: %s (see amoeba bench --help)\n", what.c_str());
  return kExitBadInput;
}

int cmd_bench(int argc, char** argv) {
  bool quick = false, report_only = false, keep_runs = false;
  fs::path out = fs::path(kSourceDir) / "results" / "accuracy-cost.md", runs;
  int jobs = 2;
  std::string what;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kBenchHelp, stdout);
      return kExitOk;
    } else if (arg == "--quick") {
      quick = true;
    } else if (arg == "--report-only") {
      report_only = true;
    } else if (arg == "--keep-runs") {
      keep_runs = true;
    } else if (arg == "--out" && has_value) {
      out = argv[++i];
    } else if (arg == "--runs" && has_value) {
      runs = argv[++i];
    } else if (arg == "--jobs" && has_value) {
      char* end = nullptr;
      const long j = std::strtol(argv[++i], &end, 10);
      if (end == argv[i] || *end || j < 1 || j > 64) return bad("--jobs: must be 1..64");
      jobs = static_cast<int>(j);
    } else if (arg.rfind("--", 0) == 0) {
      return bad("unknown option " + arg);
    } else if (what.empty()) {
      what = arg;
    } else {
      return bad("unexpected argument " + arg);
    }
  }
  if (what != "accuracy") return bad("give the study to run: accuracy");
  if (out.extension() != ".md") return bad("--out: must name a .md file");
  if (!fs::is_directory(fs::absolute(out).parent_path()))
    return bad("--out: folder " + fs::absolute(out).parent_path().string() + " does not exist");
  if (runs.empty()) runs = fs::path(out).replace_extension(".runs");

  const fs::path motile_path = fs::path(kSourceDir) / "engine" / "scenes" / "motile.json";
  const auto motile = parse_json_file(motile_path.string());
  const auto study = sweep::accuracy::make_study(motile, quick, apply_preset);
  const auto cases = sweep::accuracy::cases(study);
  fs::create_directories(runs);
  sweep::accuracy::RunOptions ro;
  ro.runs_dir = fs::absolute(runs);
  ro.engine = sweep::self_executable();
  ro.jobs = jobs;
  ro.keep_runs = keep_runs;
  const auto results = report_only ? sweep::accuracy::load_results(cases, ro.runs_dir)
                                   : sweep::accuracy::run_cases(cases, ro);
  sweep::accuracy::ReportOptions rep;
  rep.out = out;
  rep.engine_version = kGitDescribe;
  rep.paper_points =
      sweep::load_plan(fs::path(kSourceDir) / "sweep" / "examples" / "paper.json").points().size();
  for (const Preset& p : presets())
    rep.presets.push_back({{"name", p.name}, {"doc", p.doc}, {"cells_per_eps", p.cells_per_eps},
                           {"integrator", p.integrator}, {"tolerance", p.tolerance},
                           {"cytosol_scheme", p.cytosol_scheme},
                           {"reinit_every", p.reinit_every}});
  return sweep::accuracy::write_report(study, results, rep);
}

}  // namespace

Command bench_command() {
  return {"bench", "accuracy: what accuracy costs in time (the accuracy study)", cmd_bench};
}

}  // namespace amoeba
