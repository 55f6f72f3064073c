// Subcommands of the sweep module: argument parsing only; the work is in the other files.
#include <unistd.h>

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
#include "sweep/orchestrator.hpp"
#include "sweep/plan.hpp"
#include "sweep/pool.hpp"
#include "sweep/plot.hpp"
#include "sweep/query.hpp"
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

int cmd_plot(int argc, char** argv) {
  constexpr const char* help =
      "usage: amoeba plot phase-diagram --db results/NAME.db -o pd.png [--title TEXT]\n"
      "                                 [--python /usr/bin/python3]\n\n"
      "The phase diagram: kC (y) against k_sigma (x), colour = motility class, marker = shape,\n"
      "one panel per initial profile. Needs python3 with matplotlib.\n";
  int rc = 0;
  auto args = parse(argc, argv, {"--db", "-o", "--title", "--python"}, {}, help, &rc);
  if (!args) return rc;
  if (args->positional.size() != 1 || args->positional[0] != "phase-diagram")
    return bad(argv[0], "the only plot is 'phase-diagram'");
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

}  // namespace

std::vector<Command> sweep_commands() {
  return {
      {"sweep", "run a sweep file's points into a results database", cmd_sweep},
      {"resume", "continue an interrupted sweep", cmd_resume},
      {"status", "progress, failures and ETA of a sweep database", cmd_status},
      {"query", "export points of a sweep database as csv or json", cmd_query},
      {"plot", "plot phase-diagram: the motility phase diagram of a sweep", cmd_plot},
      {"reclassify", "re-run the analysis of a sweep's finished runs", cmd_reclassify},
  };
}

}  // namespace amoeba
