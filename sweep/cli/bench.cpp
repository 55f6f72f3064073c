// `amoeba bench accuracy`: what accuracy costs in time. Runs the validation scenes under each
// ladder of numerical choices (sweep/study/accuracy_cases.hpp), keeps every finished case in the
// runs folder (an interrupted study continues), and writes the report and its figures.
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>

#include "amoeba/version.hpp"
#include "cli/command_line.hpp"
#include "cli/guarded.hpp"
#include "input/json_parse.hpp"
#include "scene/data_dirs.hpp"
#include "scene/preset.hpp"
#include "sweep/cli/commands.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/process/pool.hpp"
#include "sweep/study/accuracy_report.hpp"
#include "sweep/study/accuracy_runner.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;

constexpr const char* kBenchDescription =
    "amoeba bench accuracy --out REPORT.md [--quick] [--runs DIR] [--jobs J] [--report-only]\n"
    "                      [--keep-runs] [--project SWEEP.json]\n\n"
    "Runs the accuracy study: a validation set of scenes (frozen-cell RD profiles and motile\n"
    "cells of every class) under ladders of numerical choices (presets, tolerance, grid at\n"
    "fixed eps and at fixed eps/h, box size, reinitialisation, flow model, time integration,\n"
    "run length), each against its finest rung, and writes REPORT.md (the checkout's is\n"
    "results/accuracy-cost.md) with REPORT.png (error against CPU\n"
    "seconds per simulated second) and REPORT-scaling.png (cost against N). Cases run as\n"
    "`amoeba run` processes, J at a time, into DIR (default REPORT.runs beside the report); a\n"
    "finished case is kept there, so an interrupted study continues and --report-only\n"
    "rewrites the report from what finished. --quick: a tiny study (N = 32, 16 s runs) for\n"
    "checking the command. Costs are CPU seconds of the engine process (wall time on an idle\n"
    "core). --project: the preset table also gives what SWEEP.json would cost at each preset.";

int cmd_bench(int argc, char** argv) {
  bool quick = false, report_only = false, keep_runs = false;
  fs::path out, runs, projected;
  int jobs = 2;
  std::string what;
  CLI::App app(kBenchDescription, "amoeba bench");
  app.add_option("study", what, "the study to run: accuracy")
      ->required()
      ->check(CLI::IsMember({"accuracy"}));
  app.add_flag("--quick", quick, "a tiny study that checks the command");
  app.add_option("--out", out, "the report (.md); figures beside it")
      ->required()
      ->type_name("REPORT.md");
  app.add_option("--project", projected, "a sweep file whose cost the preset table projects")
      ->type_name("SWEEP.json");
  app.add_option("--runs", runs, "where finished cases are kept (default REPORT.runs)")
      ->type_name("DIR");
  app.add_option("--jobs", jobs, "cases run at a time")->check(CLI::Range(1, 64));
  app.add_flag("--report-only", report_only, "rewrite the report from the kept cases only");
  app.add_flag("--keep-runs", keep_runs, "keep each case's run.h5 (large)");
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  if (out.extension() != ".md") return bad_arguments(app, "--out: must name a .md file");
  if (!fs::is_directory(fs::absolute(out).parent_path()))
    return bad_arguments(
        app, "--out: folder " + fs::absolute(out).parent_path().string() + " does not exist");
  if (runs.empty()) runs = fs::path(out).replace_extension(".runs");

  // The sweep to project is read before any case runs: a bad file is refused first.
  std::optional<sweep::Plan> projection;
  if (!projected.empty()) {
    if (const int code = guarded("amoeba bench", [&] {
          projection = sweep::load_plan(projected);
          return kExitOk;
        }))
      return code;
  }
  const fs::path motile_path = fs::path(scenes_dir()) / "motile.json";
  nlohmann::json motile;
  try {
    motile = parse_json_file(motile_path.string());
  } catch (const JsonError& e) {  // the shipped data is missing or damaged: not the user's input
    std::fprintf(stderr, "amoeba bench: %s: %s\n", motile_path.c_str(), e.what());
    return kExitFailure;
  }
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
  if (projection) {
    rep.projected_sweep = projection->name;
    for (const auto& p : projection->points()) {
      ++rep.projected_points;
      rep.projected_sim_seconds += p.scene["time"]["end"].get<double>();
    }
  }
  for (const Preset& p : presets())
    rep.presets.push_back({{"name", p.name},
                           {"doc", p.doc},
                           {"cells_per_eps", p.cells_per_eps},
                           {"integrator", p.integrator},
                           {"tolerance", p.tolerance},
                           {"cytosol_scheme", p.cytosol_scheme},
                           {"reinit_every", p.reinit_every}});
  return sweep::accuracy::write_report(study, results, rep);
}

}  // namespace

std::vector<Command> study_commands() {
  return {{"bench", "accuracy: what accuracy costs in time (the accuracy study)", cmd_bench}};
}

}  // namespace amoeba
