// Subcommands of the sweep module: argument parsing (CLI11) only; the work is in the other files.
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>

#include "sweep/cli/commands.hpp"

#include "cli/command_line.hpp"
#include "cli/guarded.hpp"
#include "input/atomic_file.hpp"
#include "input/one_line.hpp"
#include "input/json_parse.hpp"
#include "sweep/claims/claims.hpp"
#include "sweep/claims/claims_report.hpp"
#include "sweep/labels/label_server.hpp"
#include "sweep/labels/labels.hpp"
#include "sweep/backends/backend.hpp"
#include "sweep/orchestrator/orchestrator.hpp"
#include "sweep/publish/generators.hpp"
#include "sweep/publish/publish.hpp"
#include "sweep/orchestrator/status.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/process/pool.hpp"
#include "sweep/refine/refine.hpp"
#include "sweep/refine/refine_check.hpp"
#include "sweep/report/plot.hpp"
#include "sweep/report/plot_chemotaxis.hpp"
#include "sweep/report/plot_rd_period.hpp"
#include "sweep/report/report.hpp"
#include "sweep/report/run_length_check.hpp"
#include "sweep/report/run_plots.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/sqlite.hpp"
#include "sweep/store/store.hpp"
#include "sweep/task/task.hpp"

namespace amoeba {

namespace {

namespace fs = std::filesystem;

int bad(const char* command, const std::string& what) {
  std::fprintf(stderr, "%s: %s (see amoeba %s --help)\n", command, one_line(what).c_str(), command);
  return kExitBadInput;
}

// sbatch --time: minutes, M:S, H:M:S, D-H, D-H:M, D-H:M:S.
bool slurm_time(const std::string& t) {
  static const std::regex form(R"(\d+(:\d+){0,2}|\d+-\d+(:\d+){0,2})");
  return std::regex_match(t, form);
}

struct OrchestratorArgs {
  sweep::Options opt;
  std::string db, backend = "local";
};

// The default of every "how many at once" option: the machine's cores.
int core_count() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores ? static_cast<int>(cores) : 1;
}

// The options of sweep, resume and reclassify (the last without the backend's).
void add_orchestrator_options(CLI::App& app, OrchestratorArgs& a, bool backends) {
  a.opt.workers = core_count();
  app.add_option("--db", a.db, "the sweep database (runs go to its folder, NAME.runs/)")
      ->required();
  app.add_option("--workers", a.opt.workers,
                 "simultaneous local worker processes (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  app.add_flag(
      "--quiet", [&a](std::int64_t) { a.opt.progress = false; }, "no progress bar");
  if (!backends) return;
  app.add_option("--refine", a.opt.refine_levels,
                 "after the grid, split every kC x k_sigma cell whose corners differ in class and "
                 "run the new points, down to LEVELS halvings of the spacing (default 0)")
      ->check(CLI::Range(0, sweep::kMaxRefineLevels));
  app.add_flag("--allow-engine-change", a.opt.allow_engine_change,
               "accept finished points simulated by another engine build");
  std::vector<std::string> kinds;
  for (const sweep::BackendKind* k : sweep::backend_kinds()) kinds.push_back(k->name);
  app.add_option("--backend", a.backend, "where tasks run: local (default) or slurm")
      ->check(CLI::IsMember(kinds));
  auto& s = a.opt.slurm;
  app.add_option("--partition", s.partition, "slurm: the partition (default: the cluster's)")
      ->check([](const std::string& p) {
        return p.empty() || std::any_of(p.begin(), p.end(),
                                        [](unsigned char c) { return std::isspace(c) != 0; })
                   ? std::string("must be a partition name (no spaces)")
                   : std::string();
      });
  app.add_option("--time", s.time, "slurm: time limit per array task (sbatch --time)")
      ->check([](const std::string& t) {
        return slurm_time(t) ? std::string()
                             : std::string("must be minutes, M:S, H:M:S, D-H, D-H:M or D-H:M:S");
      });
  app.add_option("--array-max", s.array_max, "slurm: array tasks running at once (default: all)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--chunk", s.chunk, "slurm: points per array task (default 1)")
      ->check(CLI::Range(1, 100000));
  app.add_flag(
      "--no-wait", [&a](std::int64_t) { a.opt.wait = false; },
      "slurm: submit and return; gather later with amoeba collect or resume");
}

// Cross-option rules CLI11 does not state; the exit code, or nullopt to go on.
std::optional<int> finish_orchestrator_args(const char* command, const CLI::App& app,
                                            OrchestratorArgs& a) {
  a.opt.db = fs::absolute(a.db);
  a.opt.engine = sweep::self_executable();
  a.opt.backend = a.backend;
  // The --partition ... --no-wait options are the Slurm backend's own.
  if (&sweep::backend_kind(a.backend) != &sweep::slurm_kind())
    for (const char* name : {"--partition", "--time", "--array-max", "--chunk", "--no-wait"})
      if (app.get_option_no_throw(name) && app.count(name) > 0)
        return bad(command, std::string(name) + ": only with --backend slurm");
  return std::nullopt;
}

constexpr const char* kSweepHelp =
    "Runs every point of the sweep file (schemas/sweep.schema.json) not yet in the database,\n"
    "each as a task (`amoeba run`, then `amoeba analyze`) in a local worker process or a Slurm\n"
    "array task; results go to SQLite (schemas/sweep.sql). Points are named by the hash of\n"
    "their scene, so editing the sweep adds only the new points. With `run_length` in the\n"
    "file a run stops early once its class has settled (results/early-stop.md). SIGINT/SIGTERM\n"
    "stop cleanly (see amoeba resume); Slurm tasks keep running and are gathered later.";

// The exit codes of sweep, resume, reclassify and collect (README lists every command's).
constexpr const char* kOrchestratorFooter =
    "exit codes: 0 every point finished (an ill-posed point, stopped by the model, is an\n"
    "outcome); 1 unexpected error, or another orchestrator holds the database; 2 invalid sweep\n"
    "file, arguments or database (a sweep file is checked whole first: nothing is written);\n"
    "4 stopped by SIGINT/SIGTERM or points left interrupted (amoeba resume); 5 some points\n"
    "failed (amoeba status lists them).";

int cmd_sweep(int argc, char** argv) {
  CLI::App app{kSweepHelp, "amoeba sweep"};
  app.footer(kOrchestratorFooter);
  OrchestratorArgs a;
  std::string file;
  app.add_option("SWEEP", file, "the sweep file (JSON)")->required();
  add_orchestrator_options(app, a, true);
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (auto rc = finish_orchestrator_args(argv[0], app, a)) return *rc;
  a.opt.sweep_file = fs::absolute(file);
  return sweep::orchestrate(sweep::Mode::Sweep, a.opt);
}

int cmd_resume(int argc, char** argv) {
  CLI::App app{
      "Continues a sweep after SIGINT, SIGTERM, SIGKILL, a reboot or cancelled Slurm tasks:\n"
      "finished points are kept, results of tasks that ended are gathered, tasks still queued\n"
      "or running in Slurm are watched, interrupted points continue from their checkpoint,\n"
      "leftover local workers of a killed orchestrator are killed first. Refuses if finished\n"
      "points came from another engine build.",
      "amoeba resume"};
  app.footer(kOrchestratorFooter);
  OrchestratorArgs a;
  add_orchestrator_options(app, a, true);
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (auto rc = finish_orchestrator_args(argv[0], app, a)) return *rc;
  return sweep::orchestrate(sweep::Mode::Resume, a.opt);
}

int cmd_reclassify(int argc, char** argv) {
  CLI::App app{
      "Runs `amoeba analyze` again on the stored run.h5 of every point whose simulation\n"
      "finished, replacing its class, shape, metrics and classifier version. Simulates nothing.",
      "amoeba reclassify"};
  app.footer(kOrchestratorFooter);
  OrchestratorArgs a;
  add_orchestrator_options(app, a, false);
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (auto rc = finish_orchestrator_args(argv[0], app, a)) return *rc;
  return sweep::orchestrate(sweep::Mode::Reclassify, a.opt);
}

int cmd_collect(int argc, char** argv) {
  CLI::App app{
      "Gathers into the database the result files of tasks that ended (a sweep submitted to\n"
      "Slurm with --no-wait, or whose orchestrator stopped watching). Starts nothing; points\n"
      "whose tasks ended without a result become interrupted, for amoeba resume.",
      "amoeba collect"};
  app.footer(kOrchestratorFooter);
  OrchestratorArgs a;
  app.add_option("--db", a.db, "the sweep database")->required();
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (auto rc = finish_orchestrator_args(argv[0], app, a)) return *rc;
  a.opt.progress = false;
  return sweep::orchestrate(sweep::Mode::Collect, a.opt);
}

int cmd_task(int argc, char** argv) {
  CLI::App app{
      "Runs prepared run directories of a sweep (written by its orchestrator): simulation,\n"
      "analysis, then DIR/result.json. Started by the sweep backends, not by hand.",
      "amoeba task"};
  std::vector<std::string> dirs;
  std::string manifest;
  long index = -1, chunk = 1;
  app.add_option("DIR", dirs, "prepared run directories");
  auto* m = app.add_option("--manifest", manifest, "a file of run directories, one a line");
  app.add_option("--index", index, "with --manifest: the Slurm array index")
      ->check(CLI::NonNegativeNumber)
      ->needs(m);
  app.add_option("--chunk", chunk, "with --manifest: directories per array index")
      ->check(CLI::Range(1L, 100000L))
      ->needs(m);
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (manifest.empty() == dirs.empty())
    return bad(argv[0], "give run directories, or --manifest FILE --index I");
  if (!manifest.empty() && index < 0) return bad(argv[0], "--index: required with --manifest");
  return guarded<sweep::NoSweepYet>(argv[0], [&] {
    std::vector<fs::path> paths(dirs.begin(), dirs.end());
    if (!manifest.empty()) paths = sweep::chunk_of(manifest, index, chunk);
    return sweep::run_tasks(paths);
  });
}

int cmd_status(int argc, char** argv) {
  CLI::App app{
      "Counts of points by state (with their Slurm states when they run there), the\n"
      "orchestrator at work (if any), an ETA, and every failed point with its reason. Safe\n"
      "while a sweep runs.",
      "amoeba status"};
  std::string db;
  app.add_option("--db", db, "the sweep database")->required();
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (!fs::exists(db)) return bad(argv[0], "--db: no database '" + db + "'");
  return guarded<sweep::NoSweepYet>(argv[0], [&] {
    sweep::print_status(db, std::cout);
    return kExitOk;
  });
}

int cmd_run_length_check(int argc, char** argv) {
  CLI::App app{
      "Replays early stop on a sweep whose runs went to their end: each finished run is looked\n"
      "at every check_interval seconds (as a task in pieces would look at it) and each policy is\n"
      "applied; prints, per policy, the runs it stops early, the simulated and wall time left,\n"
      "and every class that differs from the full-length one (Markdown).",
      "amoeba run-length-check"};
  std::string db;
  std::vector<std::string> policies;
  app.add_option("--db", db, "the sweep database")->required();
  app.add_option("--policy", policies,
                 "a run_length object as in a sweep file, e.g. '{\"periods\": 1}' (repeatable; "
                 "default: the defaults)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  return guarded<sweep::NoSweepYet>(argv[0], [&] {
    std::vector<analysis::RunLengthPolicy> parsed;
    for (const auto& text : policies) {
      const auto j = nlohmann::json::parse(text, nullptr, false);
      if (j.is_discarded()) return bad(argv[0], "--policy: not JSON: " + text);
      parsed.push_back(sweep::parse_run_length(j, "--policy"));
    }
    if (parsed.empty()) parsed.emplace_back();
    if (!fs::exists(db)) return bad(argv[0], "--db: no database '" + db + "'");
    sweep::check_run_length(db, parsed, std::cout);
    return kExitOk;
  });
}

int cmd_refine_check(int argc, char** argv) {
  CLI::App app{
      "Compares a refined phase diagram with probes: points of the uniform grid of its finest\n"
      "spacing, run in a sweep of their own with the same scene. Each probe's class is set\n"
      "against what the refined diagram says there (the class of the cell refinement left\n"
      "alone because its corners agree, or the refinement's own run of that point); prints the\n"
      "count that differ (borders refinement missed) and a table (Markdown).",
      "amoeba refine-check"};
  std::string db, probes;
  int levels = 0;
  app.add_option("--db", db, "the refined sweep database")->required();
  app.add_option("--probes", probes, "the probes' sweep database")->required();
  app.add_option("--refine", levels, "the levels the diagram was refined to")
      ->required()
      ->check(CLI::Range(1, sweep::kMaxRefineLevels));
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (!fs::exists(db)) return bad(argv[0], "--db: no database '" + db + "'");
  if (!fs::exists(probes)) return bad(argv[0], "--probes: no database '" + probes + "'");
  return guarded<sweep::NoSweepYet>(argv[0], [&] {
    sweep::check_refinement(db, probes, levels, std::cout);
    return kExitOk;
  });
}

int cmd_query(int argc, char** argv) {
  std::string columns_help = "comma-separated, of:";
  for (const auto& c : sweep::queryable_columns()) columns_help += " " + c;
  CLI::App app{
      "Prints points (csv by default). Every --where must hold (KEY equals VALUE); values are\n"
      "data, never SQL.",
      "amoeba query"};
  std::string db, format = "csv", columns;
  std::vector<std::string> where;
  app.add_option("--db", db, "the sweep database")->required();
  app.add_option("--where", where, "KEY=VALUE (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--columns", columns, columns_help);
  app.add_option("--format", format, "csv or json")->check(CLI::IsMember({"csv", "json"}));
  bool frequencies = false;
  app.add_flag("--frequencies", frequencies,
               "print the class frequencies of each cell of replicates instead (view "
               "class_frequencies)")
      ->excludes(app.get_option("--where"))
      ->excludes(app.get_option("--columns"));
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  return guarded<sweep::NoSweepYet>(argv[0], [&] {
    std::vector<sweep::Filter> filters;
    for (const auto& w : where) filters.push_back(sweep::parse_filter(w));
    std::vector<std::string> cols = sweep::default_columns();
    if (!columns.empty()) {
      cols.clear();
      std::stringstream ss(columns);
      for (std::string c; std::getline(ss, c, ',');) cols.push_back(c);
    }
    if (!fs::exists(db)) return bad(argv[0], "--db: no database '" + db + "'");
    sweep::Store store(db, sweep::Database::Mode::ReadOnly);
    const auto table = frequencies ? sweep::class_frequencies(store.db())
                                   : sweep::select_points(store.db(), cols, filters);
    if (format == "csv")
      sweep::write_csv(std::cout, table);
    else
      sweep::write_json(std::cout, table);
    return kExitOk;
  });
}

int cmd_claims(int argc, char** argv) {
  CLI::App app{
      "Evaluates the paper's claims (sweep/claims/paper-claims.json, carried by the binary; or\n"
      "--claims FILE, schemas/claims.md) on the finished points of sweep databases or of the\n"
      "result tables they were exported to (amoeba export): per claim a verdict (holds,\n"
      "partly, fails, not covered) and the numbers that decided it.",
      "amoeba claims"};
  std::vector<std::string> dbs;
  std::string claims_file, format = "text", only;
  app.add_option("--db", dbs,
                 "a sweep database or result table (repeatable; a scene in two counts once)")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--claims", claims_file, "a claims file instead of the paper's");
  app.add_option("--format", format, "text, markdown or json")
      ->check(CLI::IsMember({"text", "markdown", "json"}));
  app.add_option("--only", only, "evaluate one claim, by id");
  double kC_scale = 1, k_sigma_scale = 1;
  app.add_option("--kC-scale", kC_scale,
                 "judge the databases as the paper's diagram stretched this much along kC (its "
                 "claims' kC bounds times this; default 1)")
      ->check(CLI::PositiveNumber);
  app.add_option("--k-sigma-scale", k_sigma_scale, "the same along k_sigma (default 1)")
      ->check(CLI::PositiveNumber);
  bool per_set = false;
  app.add_flag("--per-set", per_set,
               "score each parameter set apart (a search's cases, any axis besides kC, k_sigma, "
               "the start and replicates), best first");
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  return guarded<sweep::NoSweepYet>(argv[0], [&] {
    nlohmann::json doc;
    try {
      doc = claims_file.empty() ? parse_json(sweep::paper_claims_text())
                                : parse_json_file(claims_file);
    } catch (const JsonError& e) {
      return bad(argv[0], "--claims: " + claims_file + ": " + e.what());
    }
    auto claims = sweep::parse_claims(doc, claims_file.empty() ? "paper-claims" : "claims");
    sweep::scale_diagram(claims, kC_scale, k_sigma_scale);
    if (!only.empty()) {
      std::erase_if(claims, [&](const sweep::Claim& c) { return c.id != only; });
      if (claims.empty()) return bad(argv[0], "--only: no claim '" + only + "'");
    }
    std::vector<fs::path> paths;
    for (const auto& d : dbs) {
      if (!fs::exists(d)) return bad(argv[0], "--db: no database '" + d + "'");
      paths.emplace_back(d);
    }
    const auto data = sweep::load_result_table(paths);
    const auto kind = format == "json"       ? sweep::ClaimsFormat::json
                      : format == "markdown" ? sweep::ClaimsFormat::markdown
                                             : sweep::ClaimsFormat::text;
    if (per_set) {
      sweep::write_set_scores(std::cout, kind, sweep::score_parameter_sets(claims, data), data,
                              dbs);
      return kExitOk;
    }
    const auto results = sweep::evaluate_claims(claims, data);
    sweep::write_claims_report(std::cout, kind, results, data, dbs);
    return kExitOk;
  });
}

int cmd_export(int argc, char** argv) {
  CLI::App app{
      "Writes the finished points of a sweep database as a result table (schemas/result-\n"
      "table.md): axes, class, shape, RD pattern and every scalar of the analysis, one point a\n"
      "line; small enough to commit (results/data/), read by amoeba claims and amoeba publish.",
      "amoeba export"};
  std::string db, output;
  app.add_option("--db", db, "the sweep database")->required();
  app.add_option("-o,--output", output, "the table file (JSON)")->required();
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (!fs::exists(db)) return bad(argv[0], "--db: no database '" + db + "'");
  return guarded<sweep::NoSweepYet>(argv[0], [&] {
    const auto table = sweep::load_result_table({fs::path(db)});
    std::ostringstream text;
    sweep::write_result_table(text, table, table.sweeps.empty() ? "" : table.sweeps.front());
    write_atomically(output, text.str(), true);
    std::fprintf(stderr, "%s: %zu finished points (%zu not finished, left out)\n", output.c_str(),
                 table.points.size(), table.unfinished);
    return kExitOk;
  });
}

int cmd_publish(int argc, char** argv) {
  std::string generators_help;
  for (const auto& g : sweep::generators()) generators_help += "\n  " + g.name + ": " + g.summary;
  CLI::App app{
      "Remakes the marked parts of README.md and results/*.md from the committed result tables\n"
      "(results/data/NAME.json, amoeba export). A part is marked\n"
      "  <!-- publish: GENERATOR TABLE... KEY=VALUE... -->text<!-- end publish -->\n"
      "and its text is replaced by what the generator writes. Generators:" +
          generators_help,
      "amoeba publish"};
  std::string root = ".";
  bool check = false;
  std::vector<std::string> documents;
  app.add_option("--root", root, "the repository (default: the current folder)");
  app.add_flag("--check", check,
               "change nothing; exit 1 if a part differs from what publishing would write");
  app.add_option("documents", documents,
                 "documents relative to the root (default: README.md "
                 "and results/*.md)");
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (!fs::is_directory(root)) return bad(argv[0], "--root: no folder '" + root + "'");
  return guarded<sweep::NoSweepYet>(argv[0], [&] {
    std::vector<fs::path> docs(documents.begin(), documents.end());
    if (docs.empty()) docs = sweep::published_documents(root);
    int differ = 0;
    for (const auto& part : sweep::publish(root, docs, check)) {
      differ += part.changed;
      std::printf("%s:%d %s: %s\n", part.document.string().c_str(), part.line,
                  part.directive.c_str(),
                  !part.changed ? "as published"
                  : check       ? "DIFFERS"
                                : "rewritten");
    }
    if (check && differ) {
      std::fprintf(stderr,
                   "publish: %d part(s) differ from the result tables (run amoeba "
                   "publish)\n",
                   differ);
      return kExitFailure;
    }
    return kExitOk;
  });
}

// Plots and movies of one run file; what was drawn goes to stdout as one JSON line.
int run_picture(const char* command, const sweep::RunPlotOptions& opt) {
  return guarded<sweep::NoSweepYet>(command, [&] {
    const auto facts = sweep::plot_run(opt);
    std::printf("%s\n", facts.dump().c_str());
    std::fprintf(stderr, "wrote %s\n", opt.out.c_str());
    return kExitOk;
  });
}

int cmd_plot(int argc, char** argv) {
  CLI::App app{
      "amoeba plot phase-diagram|rd-period|chemotaxis --db results/NAME.db -o pd.png  |  "
      "amoeba plot KIND RUN.h5 -o OUT.png\n\n"
      "phase-diagram: kC (y) against k_sigma (x), colour = motility class (undetermined points\n"
      "hollow), marker = shape, one panel per initial profile; the legend (with counts) goes to\n"
      "stdout as one JSON line. KIND, of one run file: trajectory (centre-of-mass path with cell\n"
      "contours coloured by the activator), series (speed, elongation, polarity, RD angle),\n"
      "vacf, timeline (the class of each 300 s window every 50 s, with its margin), kymograph\n"
      "(cortex activator: angle x time), flow (co-moving cytosolic and cortical\n"
      "flow at the snapshot nearest --time, default the last); a run plot prints what it drew\n"
      "(axis ranges, counts) as one JSON line. rd-period (the paper's Fig. 5D): the mean RD\n"
      "period of every finished point over [--from, end of run] against k_sigma, one series per\n"
      "profile, marker = the settled pattern (--kC keeps one row of the sweep). chemotaxis: a\n"
      "sweep over the cue steepness /effects/chemotaxis/g (with g = 0): paths, the angle to the\n"
      "cue against time, the deflection toward it and its turning time against g; prints the\n"
      "table (Markdown). Needs python3 with matplotlib, numpy, h5py.",
      "amoeba plot"};
  std::string kind, db, out, run, python;
  std::optional<double> time;
  sweep::PlotOptions opt;
  std::vector<std::string> kinds{"phase-diagram", "rd-period", "chemotaxis"};
  std::optional<double> from, kC, within, smooth;
  for (const auto& k : sweep::run_plot_kinds()) kinds.push_back(k);
  app.add_option("PLOT", kind, "the plot")->required()->check(CLI::IsMember(kinds));
  app.add_option("RUN", run, "the run file (run plots)");
  app.add_option("--db", db, "the sweep database (phase-diagram, rd-period, chemotaxis)");
  app.add_option("-o", out, "the PNG to write")->required();
  app.add_option("--title", opt.title, "a title");
  app.add_option("--time", time, "flow: the snapshot nearest this time, s");
  app.add_option("--from", from, "rd-period: the window starts here, s (default 900)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--kC", kC, "rd-period: only the points at this kC");
  app.add_option("--within", within,
                 "chemotaxis: aligned when the velocity stays this close to the cue, degrees "
                 "(default 30)")
      ->check(CLI::Range(0.0, 180.0));
  app.add_option("--smooth", smooth, "chemotaxis: the velocity's running average, s (default 20)")
      ->check(CLI::PositiveNumber);
  app.add_option("--python", python, "the python3 to run (default /usr/bin/python3)");
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  const bool of_sweep = kind == "phase-diagram" || kind == "rd-period" || kind == "chemotaxis";
  if ((from || kC) && kind != "rd-period") return bad(argv[0], "--from, --kC: only for rd-period");
  if ((within || smooth) && kind != "chemotaxis")
    return bad(argv[0], "--within, --smooth: only for chemotaxis");
  if (!opt.title.empty() && kind == "chemotaxis")
    return bad(argv[0], "--title: not for chemotaxis (its panels carry their own)");
  if (!of_sweep) {
    if (run.empty()) return bad(argv[0], "a run plot needs the run file");
    if (!db.empty()) return bad(argv[0], "--db: only for phase-diagram, rd-period, chemotaxis");
    sweep::RunPlotOptions r;
    r.kind = kind;
    r.run = run;
    r.out = out;
    r.time = time;
    r.title = opt.title;
    if (!python.empty()) r.python = python;
    return run_picture(argv[0], r);
  }
  if (!run.empty()) return bad(argv[0], kind + " takes no run file");
  if (time) return bad(argv[0], "--time: only for run plots");
  if (db.empty()) return bad(argv[0], "--db: required for " + kind);
  if (!fs::exists(db)) return bad(argv[0], "--db: no database '" + db + "'");
  if (fs::path(out).extension() != ".png") return bad(argv[0], "-o: must name a .png file");
  if (kind == "rd-period") {
    sweep::RdPeriodOptions r;
    r.db = db;
    r.out = out;
    if (from) r.from = *from;
    r.kC = kC;
    r.title = opt.title;
    if (!python.empty()) r.python = python;
    return guarded<sweep::NoSweepYet>(argv[0], [&] { return sweep::plot_rd_period(r); });
  }
  if (kind == "chemotaxis") {
    sweep::ChemotaxisPlotOptions c;
    c.db = db;
    c.out = out;
    if (within) c.within = *within;
    if (smooth) c.smooth = *smooth;
    if (!python.empty()) c.python = python;
    return guarded<sweep::NoSweepYet>(argv[0], [&] { return sweep::plot_chemotaxis(c); });
  }
  opt.db = db;
  opt.out = out;
  if (!python.empty()) opt.python = python;
  return guarded<sweep::NoSweepYet>(argv[0], [&] { return sweep::plot_phase_diagram(opt); });
}

int cmd_render(int argc, char** argv) {
  CLI::App app{
      "amoeba render RUN.h5 -o run.mp4|run.gif [--fps F]\n\n"
      "A movie of a run: one frame per snapshot, the activator with the cell contour in the box\n"
      "frame. .mp4 needs ffmpeg (Debian package ffmpeg); .gif needs only python3-pil. Prints the\n"
      "frame count as one JSON line on stdout.",
      "amoeba render"};
  sweep::RunPlotOptions r;
  std::string run, out, python;
  r.kind = "movie";
  app.add_option("RUN", run, "the run file")->required();
  app.add_option("-o", out, "the movie to write (.mp4 or .gif)")->required();
  app.add_option("--fps", r.fps, "frames per second (default 10)");
  app.add_option("--title", r.title, "a title");
  app.add_option("--python", python, "the python3 to run (default /usr/bin/python3)");
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  r.run = run;
  r.out = out;
  if (!python.empty()) r.python = python;
  return run_picture(argv[0], r);
}

int cmd_report(int argc, char** argv) {
  CLI::App app{
      "amoeba report --db results/NAME.db -o DIR [--no-movies] [--label [--show-axes]]\n\n"
      "One static HTML report of a sweep, readable offline (DIR/index.html): the phase diagram,\n"
      "a table of every point, and per simulated point a page with its trajectory, series,\n"
      "VACF, kymograph and flow plots and its movie (mp4 with ffmpeg, else gif). DIR is built\n"
      "beside itself and replaces an earlier report only when complete.\n\n"
      "--label writes the labelling page instead: per finished point, named only by its id,\n"
      "its movie, trajectory with contours and kymograph, no classifier output and no computed\n"
      "number, and a form (class, shape, note) that `amoeba labels serve` saves. The start\n"
      "profile, kC and k_sigma of each point are shown only with --show-axes.",
      "amoeba report"};
  sweep::ReportOptions opt;
  std::string db, out, python;
  bool no_movies = false;
  app.add_option("--db", db, "the sweep database")->required();
  app.add_option("-o", out, "the report folder")->required();
  app.add_flag("--no-movies", no_movies, "plots only");
  app.add_flag("--label", opt.label, "the labelling page instead of the report");
  app.add_flag("--show-axes", opt.show_axes, "labelling page: show each point's axes");
  app.add_option("--python", python, "the python3 to run (default /usr/bin/python3)");
  opt.jobs = core_count();
  app.add_option("--jobs", opt.jobs, "points drawn at once (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (opt.show_axes && !opt.label) return bad(argv[0], "--show-axes: only with --label");
  opt.db = db;
  opt.out = out;
  opt.movies = !no_movies;
  if (!python.empty()) opt.python = python;
  return guarded<sweep::NoSweepYet>(argv[0], [&] { return sweep::write_sweep_report(opt); });
}

int cmd_labels(int argc, char** argv) {
  CLI::App app{
      "amoeba labels serve --db results/NAME.db --page DIR [--port P]  |  amoeba labels export "
      "--db results/NAME.db -o FILE.json\n\n"
      "serve: the labelling page DIR (written by amoeba report --label) on http://127.0.0.1:P/\n"
      "(this machine only; default port 8117, 0 picks a free one), and POST /labels, which\n"
      "writes one label (point_id, class, shape, note, labeller) into the database's labels\n"
      "table with the time, in one transaction; a label the rules refuse gets HTTP 400 with one\n"
      "line naming the field and the rule, and nothing is written. Runs until Ctrl-C.\n"
      "export: every labelled point with its run file, axes and labels as JSON\n"
      "(schemas/labels.md).",
      "amoeba labels"};
  std::string action, db, page, out;
  int port = 8117;
  app.add_option("ACTION", action, "serve or export")
      ->required()
      ->check(CLI::IsMember({"serve", "export"}));
  app.add_option("--db", db, "the sweep database")->required();
  app.add_option("--page", page, "serve: the folder amoeba report --label wrote");
  app.add_option("--port", port, "serve: the port on 127.0.0.1 (0: any free one)");
  app.add_option("-o", out, "export: the JSON file to write");
  if (auto rc = parse_command_line(app, argc, argv)) return *rc;
  if (action == "serve") {
    if (page.empty()) return bad(argv[0], "--page: required for serve");
    if (!out.empty()) return bad(argv[0], "-o: only for export");
    const sweep::LabelServerOptions opt{.db = db, .page = page, .port = port};
    return guarded<sweep::NoSweepYet>(argv[0], [&] { return sweep::serve_labels(opt); });
  }
  if (out.empty()) return bad(argv[0], "-o: required for export");
  if (!page.empty() || app.count("--port")) return bad(argv[0], "--page, --port: only for serve");
  return guarded<sweep::NoSweepYet>(argv[0], [&] {
    if (!fs::exists(db)) throw InputError("--db: no database '" + db + "'");
    const fs::path folder = fs::absolute(out).parent_path();
    if (!fs::is_directory(folder))
      throw InputError("-o: folder " + folder.string() + " does not exist");
    sweep::Store store(db, sweep::Database::Mode::ReadOnly);
    const auto set = sweep::export_labels(store, db);
    write_atomically(out, set.dump(1) + "\n", false);
    std::fprintf(stderr, "wrote %s (%zu labelled points)\n", out.c_str(), set["runs"].size());
    return kExitOk;
  });
}

}  // namespace

std::vector<Command> sweep_commands() {
  return {
      {"sweep", "run a sweep file's points into a results database", cmd_sweep},
      {"resume", "continue an interrupted sweep", cmd_resume},
      {"status", "progress, failures and ETA of a sweep database", cmd_status},
      {"query", "export points of a sweep database as csv or json", cmd_query},
      {"claims", "evaluate the paper's claims on sweep databases", cmd_claims},
      {"export", "write a sweep database's results as a small table (results/data)", cmd_export},
      {"publish", "remake README's and results/'s numbers from the result tables", cmd_publish},
      {"plot",
       "plot phase-diagram of a sweep, or trajectory|series|vacf|timeline|kymograph|flow of a run",
       cmd_plot},
      {"render", "a movie (mp4 or gif) of a run file", cmd_render},
      {"report", "a static HTML report of a sweep: phase diagram, plots and movies", cmd_report},
      {"labels", "serve the labelling page and save labels, or export the labelled set",
       cmd_labels},
      {"reclassify", "re-run the analysis of a sweep's finished runs", cmd_reclassify},
      {"run-length-check", "what early stop would do to a sweep's full-length runs",
       cmd_run_length_check},
      {"refine-check", "a refined phase diagram against probes of its finest uniform grid",
       cmd_refine_check},
      {"collect", "gather the results of a sweep's Slurm tasks into its database", cmd_collect},
      {"task", "run prepared points of a sweep (started by its backends)", cmd_task},
  };
}

}  // namespace amoeba
