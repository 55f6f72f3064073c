// Subcommands of the sweep module: argument parsing only; the work is in the other files.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "app/command.hpp"
#include "input/one_line.hpp"
#include "sweep/orchestrator.hpp"
#include "sweep/plan.hpp"
#include "sweep/pool.hpp"
#include "sweep/plot.hpp"
#include "sweep/query.hpp"
#include "sweep/report.hpp"
#include "sweep/run_plots.hpp"
#include "sweep/sqlite.hpp"
#include "sweep/status.hpp"
#include "sweep/store.hpp"

namespace amoeba {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> values;  // --key VALUE (repeatable)
  std::set<std::string> flags;                             // --flag
  std::optional<std::string> one(const std::string& key) const {
    auto it = values.find(key);
    if (it == values.end()) return std::nullopt;
    return it->second.back();
  }
};

// Returns nullopt after printing help (rc 0) or an error (rc 2) into *rc.
std::optional<Args> parse(int argc, char** argv, const std::set<std::string>& valued,
                          const std::set<std::string>& flags, const char* help, int* rc) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(help, stdout);
      *rc = kExitOk;
      return std::nullopt;
    }
    if (valued.count(a)) {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s: %s needs a value (see amoeba %s --help)\n", argv[0], a.c_str(), argv[0]);
        *rc = kExitBadInput;
        return std::nullopt;
      }
      args.values[a].push_back(argv[++i]);
    } else if (flags.count(a)) {
      args.flags.insert(a);
    } else if (a.size() > 1 && a[0] == '-') {
      std::fprintf(stderr, "%s: unknown option '%s' (see amoeba %s --help)\n", argv[0], a.c_str(), argv[0]);
      *rc = kExitBadInput;
      return std::nullopt;
    } else {
      args.positional.push_back(a);
    }
  }
  return args;
}

int bad(const char* command, const std::string& what) {
  std::fprintf(stderr, "%s: %s (see amoeba %s --help)\n", command, what.c_str(), command);
  return kExitBadInput;
}

// Shared by sweep, resume and reclassify.
std::optional<sweep::Options> orchestrator_options(const char* command, const Args& args, int* rc) {
  sweep::Options opt;
  const auto db = args.one("--db");
  if (!db) {
    *rc = bad(command, "--db FILE is required");
    return std::nullopt;
  }
  opt.db = fs::absolute(*db);
  const unsigned cores = std::thread::hardware_concurrency();
  opt.workers = cores ? static_cast<int>(cores) : 1;
  if (auto w = args.one("--workers")) {
    char* end = nullptr;
    const long n = std::strtol(w->c_str(), &end, 10);
    if (w->empty() || *end || n < 1 || n > 1024) {
      *rc = bad(command, "--workers must be an integer in [1, 1024]");
      return std::nullopt;
    }
    opt.workers = static_cast<int>(n);
  }
  opt.engine = sweep::self_executable();
  opt.allow_engine_change = args.flags.count("--allow-engine-change") > 0;
  opt.progress = !args.flags.count("--quiet");
  return opt;
}

constexpr const char* kOrchestratorOptions =
    "  --db FILE               the sweep database (runs go to FILE's folder, NAME.runs/)\n"
    "  --workers K             simultaneous worker processes (default: the number of cores)\n"
    "  --allow-engine-change   accept finished points simulated by another engine build\n"
    "  --quiet                 no progress bar\n";

// resume and reclassify: work on an existing database only (no positional arguments).
int orchestrate_database(int argc, char** argv, const char* help,
                         const std::set<std::string>& flags, sweep::Mode mode) {
  int rc = 0;
  auto args = parse(argc, argv, {"--db", "--workers"}, flags, help, &rc);
  if (!args) return rc;
  if (!args->positional.empty())
    return bad(argv[0], "unexpected argument '" + args->positional[0] + "'");
  auto opt = orchestrator_options(argv[0], *args, &rc);
  if (!opt) return rc;
  return sweep::orchestrate(mode, *opt);
}

int cmd_sweep(int argc, char** argv) {
  const std::string help = std::string(
      "usage: amoeba sweep SWEEP.json --db results/NAME.db [--workers K]\n\n"
      "Runs every point of the sweep file (schemas/sweep.schema.json) not yet in the database,\n"
      "each as a separate `amoeba run` process, then `amoeba analyze`; results go to SQLite\n"
      "(schemas/sweep.sql). Points are named by the hash of their scene, so editing the sweep\n"
      "adds only the new points. SIGINT/SIGTERM stop cleanly (exit 4; see amoeba resume).\n\n") +
      kOrchestratorOptions;
  int rc = 0;
  auto args = parse(argc, argv, {"--db", "--workers"}, {"--allow-engine-change", "--quiet"},
                    help.c_str(), &rc);
  if (!args) return rc;
  if (args->positional.size() != 1) return bad(argv[0], "give exactly one sweep file");
  auto opt = orchestrator_options(argv[0], *args, &rc);
  if (!opt) return rc;
  opt->sweep_file = fs::absolute(args->positional[0]);
  return sweep::orchestrate(sweep::Mode::Sweep, *opt);
}

int cmd_resume(int argc, char** argv) {
  const std::string help = std::string(
      "usage: amoeba resume --db results/NAME.db [--workers K]\n\n"
      "Continues a sweep after SIGINT, SIGTERM, SIGKILL or a reboot: finished points are kept,\n"
      "interrupted ones continue from their checkpoint, leftover workers of a killed orchestrator\n"
      "are killed first. Refuses if finished points came from another engine build.\n\n") +
      kOrchestratorOptions;
  return orchestrate_database(argc, argv, help.c_str(), {"--allow-engine-change", "--quiet"},
                              sweep::Mode::Resume);
}

int cmd_reclassify(int argc, char** argv) {
  constexpr const char* help =
      "usage: amoeba reclassify --db results/NAME.db [--workers K] [--quiet]\n\n"
      "Runs `amoeba analyze` again on the stored run.h5 of every point whose simulation\n"
      "finished, replacing its class, shape, metrics and classifier version. Simulates nothing.\n";
  return orchestrate_database(argc, argv, help, {"--quiet"}, sweep::Mode::Reclassify);
}

int cmd_status(int argc, char** argv) {
  constexpr const char* help =
      "usage: amoeba status --db results/NAME.db\n\n"
      "Counts of points by state, the orchestrator at work (if any), an ETA, and every failed\n"
      "point with its reason. Safe while a sweep runs.\n";
  int rc = 0;
  auto args = parse(argc, argv, {"--db"}, {}, help, &rc);
  if (!args) return rc;
  const auto db = args->one("--db");
  if (!db) return bad(argv[0], "--db FILE is required");
  if (!fs::exists(*db)) return bad(argv[0], "no database '" + *db + "'");
  try {
    sweep::print_status(*db, std::cout);
  } catch (const sweep::BadInput& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "status: %s\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

int cmd_query(int argc, char** argv) {
  std::string help =
      "usage: amoeba query --db results/NAME.db [--where KEY=VALUE ...] [--columns A,B,...]\n"
      "                    [--format csv|json]\n\n"
      "Prints points (csv by default). Every --where must hold (KEY equals VALUE); values are\n"
      "data, never SQL. Columns:\n ";
  for (const auto& c : sweep::queryable_columns()) help += " " + c;
  help += "\n";
  int rc = 0;
  auto args = parse(argc, argv, {"--db", "--where", "--columns", "--format"}, {}, help.c_str(), &rc);
  if (!args) return rc;
  const auto db = args->one("--db");
  if (!db) return bad(argv[0], "--db FILE is required");
  if (!args->positional.empty()) return bad(argv[0], "unexpected argument '" + args->positional[0] + "'");
  const std::string format = args->one("--format").value_or("csv");
  if (format != "csv" && format != "json") return bad(argv[0], "--format must be csv or json");
  try {
    std::vector<sweep::Filter> filters;
    if (auto it = args->values.find("--where"); it != args->values.end())
      for (const auto& w : it->second) filters.push_back(sweep::parse_filter(w));
    std::vector<std::string> columns = sweep::default_columns();
    if (auto list = args->one("--columns")) {
      columns.clear();
      std::stringstream ss(*list);
      for (std::string c; std::getline(ss, c, ',');) columns.push_back(c);
    }
    if (!fs::exists(*db)) return bad(argv[0], "no database '" + *db + "'");
    sweep::Store store(*db, sweep::Database::Mode::ReadOnly);
    const auto table = sweep::select_points(store.db(), columns, filters);
    if (format == "csv")
      sweep::write_csv(std::cout, table);
    else
      sweep::write_json(std::cout, table);
  } catch (const sweep::BadInput& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "query: %s\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

// A finite number for option `name`, or nullopt after reporting it.
std::optional<double> number_option(const char* command, const Args& args, const std::string& name,
                                    int* rc) {
  const auto v = args.one(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (end == v->c_str() || *end || !std::isfinite(x)) {
    *rc = bad(command, name + ": not a number: '" + *v + "'");
    return std::nullopt;
  }
  return x;
}

// Plots and movies of one run file; the facts of the picture go to stdout as one JSON line.
int run_picture(const char* command, sweep::RunPlotOptions opt, const Args& args) {
  const auto out = args.one("-o");
  if (!out) return bad(command, "-o FILE is required");
  opt.out = *out;
  opt.title = args.one("--title").value_or("");
  if (auto py = args.one("--python")) opt.python = *py;
  try {
    const auto facts = sweep::plot_run(opt);
    std::printf("%s\n", facts.dump().c_str());
    std::fprintf(stderr, "wrote %s\n", opt.out.c_str());
    return kExitOk;
  } catch (const sweep::BadInput& e) {
    return bad(command, one_line(e.what()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", command, one_line(e.what()).c_str());
    return kExitFailure;
  }
}

int cmd_plot(int argc, char** argv) {
  constexpr const char* help =
      "usage: amoeba plot phase-diagram --db results/NAME.db -o pd.png [--title TEXT]\n"
      "       amoeba plot KIND RUN.h5 -o OUT.png [--time T] [--title TEXT]\n"
      "       (both: [--python /usr/bin/python3])\n\n"
      "phase-diagram: kC (y) against k_sigma (x), colour = motility class, marker = shape, one\n"
      "panel per initial profile. KIND, of one run file:\n"
      "  trajectory  centre-of-mass path with cell contours coloured by the activator\n"
      "  series      speed, elongation, polarity and RD angle against time\n"
      "  vacf        velocity autocorrelation of the analysis window\n"
      "  kymograph   cortex activator against angle and time\n"
      "  flow        co-moving cytosolic (streamlines) and cortical flow at the snapshot\n"
      "              nearest T (default: the last)\n"
      "A run plot prints what it drew (axis ranges, counts) as one JSON line on stdout. Needs\n"
      "python3 with matplotlib, numpy and h5py.\n";
  int rc = 0;
  auto args = parse(argc, argv, {"--db", "-o", "--title", "--python", "--time"}, {}, help, &rc);
  if (!args) return rc;
  if (args->positional.empty()) return bad(argv[0], "give the plot: phase-diagram or a run plot");
  if (args->positional[0] != "phase-diagram") {
    if (args->positional.size() != 2) return bad(argv[0], "a run plot takes one run file");
    if (args->one("--db")) return bad(argv[0], "--db: only for phase-diagram");
    sweep::RunPlotOptions opt;
    opt.kind = args->positional[0];
    opt.run = args->positional[1];
    opt.time = number_option(argv[0], *args, "--time", &rc);
    if (rc) return rc;
    return run_picture(argv[0], opt, *args);
  }
  if (args->positional.size() != 1) return bad(argv[0], "phase-diagram takes no run file");
  if (args->one("--time")) return bad(argv[0], "--time: only for run plots");
  sweep::PlotOptions opt;
  const auto db = args->one("--db");
  const auto out = args->one("-o");
  if (!db || !out) return bad(argv[0], "--db FILE and -o PNG are required");
  if (!fs::exists(*db)) return bad(argv[0], "no database '" + *db + "'");
  opt.db = *db;
  opt.out = *out;
  opt.title = args->one("--title").value_or("");
  if (auto py = args->one("--python")) opt.python = *py;
  try {
    return sweep::plot_phase_diagram(opt);
  } catch (const sweep::BadInput& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plot: %s\n", e.what());
    return kExitFailure;
  }
}

int cmd_render(int argc, char** argv) {
  constexpr const char* help =
      "usage: amoeba render RUN.h5 -o run.mp4|run.gif [--fps F] [--title TEXT]\n"
      "                            [--python /usr/bin/python3]\n\n"
      "A movie of a run: one frame per snapshot, the activator with the cell contour in the\n"
      "box frame. .mp4 needs ffmpeg (Debian package ffmpeg); .gif needs only python3-pil.\n"
      "Prints the frame count as one JSON line on stdout.\n";
  int rc = 0;
  auto args = parse(argc, argv, {"-o", "--fps", "--title", "--python"}, {}, help, &rc);
  if (!args) return rc;
  if (args->positional.size() != 1) return bad(argv[0], "give one run file");
  sweep::RunPlotOptions opt;
  opt.kind = "movie";
  opt.run = args->positional[0];
  if (const auto fps = number_option(argv[0], *args, "--fps", &rc)) opt.fps = *fps;
  if (rc) return rc;
  return run_picture(argv[0], opt, *args);
}

int cmd_report(int argc, char** argv) {
  constexpr const char* help =
      "usage: amoeba report --db results/NAME.db -o DIR [--no-movies]\n"
      "                     [--python /usr/bin/python3]\n\n"
      "One static HTML report of a sweep, readable offline (DIR/index.html): the phase\n"
      "diagram, a table of every point, and per simulated point a page with its trajectory,\n"
      "series, VACF, kymograph and flow plots and its movie (mp4 with ffmpeg, else gif). DIR is\n"
      "built beside itself and replaces an earlier report only when complete.\n";
  int rc = 0;
  auto args = parse(argc, argv, {"--db", "-o", "--python"}, {"--no-movies"}, help, &rc);
  if (!args) return rc;
  if (!args->positional.empty()) return bad(argv[0], "unexpected argument " + args->positional[0]);
  const auto db = args->one("--db");
  const auto out = args->one("-o");
  if (!db || !out) return bad(argv[0], "--db FILE and -o DIR are required");
  sweep::ReportOptions opt;
  opt.db = *db;
  opt.out = *out;
  opt.movies = !args->flags.count("--no-movies");
  if (auto py = args->one("--python")) opt.python = *py;
  try {
    return sweep::write_sweep_report(opt);
  } catch (const sweep::BadInput& e) {
    return bad(argv[0], one_line(e.what()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "report: %s\n", one_line(e.what()).c_str());
    return kExitFailure;
  }
}

}  // namespace

std::vector<Command> sweep_commands() {
  return {
      {"sweep", "run a sweep file's points into a results database", cmd_sweep},
      {"resume", "continue an interrupted sweep", cmd_resume},
      {"status", "progress, failures and ETA of a sweep database", cmd_status},
      {"query", "export points of a sweep database as csv or json", cmd_query},
      {"plot", "plot phase-diagram of a sweep, or trajectory|series|vacf|kymograph|flow of a run",
       cmd_plot},
      {"render", "a movie (mp4 or gif) of a run file", cmd_render},
      {"report", "a static HTML report of a sweep: phase diagram, plots and movies", cmd_report},
      {"reclassify", "re-run the analysis of a sweep's finished runs", cmd_reclassify},
  };
}

}  // namespace amoeba
