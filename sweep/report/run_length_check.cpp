#include "sweep/report/run_length_check.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "analysis/analyze.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {

namespace {

struct Run {
  std::string id, label;  // label: profile kC k_sigma
  std::string full_class;
  double end = 0, wall = 0;
  std::vector<analysis::Look> looks;  // at every multiple of the interval up to end
};

std::string label_of(const std::vector<Value>& row) {
  char text[160];
  const auto number = [](const Value& v) {
    return std::holds_alternative<double>(v) ? std::get<double>(v) : std::nan("");
  };
  std::snprintf(
      text, sizeof text, "%s kC %g k_sigma %g",
      std::holds_alternative<std::string>(row[1]) ? std::get<std::string>(row[1]).c_str() : "-",
      number(row[2]), number(row[3]));
  return text;
}

}  // namespace

void check_run_length(const std::filesystem::path& db,
                      const std::vector<analysis::RunLengthPolicy>& policies, std::ostream& out) {
  if (policies.empty()) throw InputError("run-length-check: no policy given");
  const double interval = policies.front().check_interval;
  for (const auto& p : policies)
    if (p.check_interval != interval)
      throw InputError(
          "--policy: every policy must have the same check_interval (the looks are "
          "made once)");
  Store store(db, Database::Mode::ReadOnly);
  const Table t = select_points(store.db(),
                                {"point_id", "profile", "kC", "k_sigma", "motility_class",
                                 "sim_end", "wall_seconds", "run_dir", "ended_by"},
                                {{"state", to_string(PointState::Finished)}});
  std::vector<Run> runs;
  int skipped = 0;
  for (const auto& row : t.rows) {
    // Only runs that went to their end say what the full-length class is.
    if (!std::holds_alternative<std::string>(row[8]) || std::get<std::string>(row[8]) != "end" ||
        !std::holds_alternative<std::string>(row[4]) || !std::holds_alternative<double>(row[5])) {
      ++skipped;
      continue;
    }
    Run run{std::get<std::string>(row[0]),
            label_of(row),
            std::get<std::string>(row[4]),
            std::get<double>(row[5]),
            std::holds_alternative<double>(row[6]) ? std::get<double>(row[6]) : 0.0,
            {}};
    const std::string file =
        (std::filesystem::path(std::get<std::string>(row[7])) / "run.h5").string();
    analysis::Thresholds th;
    for (double at = interval; at <= run.end * (1 + 1e-9); at += interval) {
      th.until = at;
      analysis::Look look = analysis::look_of(analysis::analyze_run(file, th).to_json());
      look.t = at;  // as the task records it: the class as of where the run rests
      run.looks.push_back(look);
    }
    runs.push_back(std::move(run));
  }
  out << "# What early stop does to the full-length runs of " << db.filename().string() << "\n\n"
      << runs.size() << " runs that went to their end, looked at every " << interval
      << " s of simulated time";
  if (skipped) out << " (" << skipped << " finished points skipped: not run to their end)";
  out << ".\n\n| periods | persistence_time | min_margin | max_margin_drop | stopped early | "
         "simulated time | wall time (est.) | classes differing "
         "|\n|---|---|---|---|---|---|---|---|\n";
  std::vector<std::vector<std::string>> differing(policies.size());
  for (std::size_t k = 0; k < policies.size(); ++k) {
    const auto& p = policies[k];
    int early = 0;
    double simulated = 0, planned = 0, wall = 0, wall_planned = 0;
    for (const Run& run : runs) {
      double stop = run.end;
      std::string cls = run.full_class;
      for (std::size_t n = 1; n <= run.looks.size(); ++n) {
        const std::vector<analysis::Look> seen(run.looks.begin(), run.looks.begin() + n);
        const analysis::Verdict v = analysis::judge(seen, p, run.end);
        if (v.ended_by == analysis::kEndedSettled) {
          stop = seen.back().t;
          cls = seen.back().motility_class;
          ++early;
          break;
        }
        if (!v.ended_by.empty()) break;
      }
      simulated += stop;
      planned += run.end;
      wall += run.wall * stop / run.end;  // cost taken as even in simulated time
      wall_planned += run.wall;
      if (cls != run.full_class)
        differing[k].push_back(run.label + ": " + cls + " at " + std::to_string(int(stop)) +
                               " s, " + run.full_class + " at the end");
    }
    char line[320];
    std::snprintf(line, sizeof line, "| %g | %g | %g | %g | %d | %.1f %% | %.1f %% | %zu |\n",
                  p.periods, p.persistence_time, p.min_margin, p.max_margin_drop, early,
                  planned > 0 ? 100 * simulated / planned : 0.0,
                  wall_planned > 0 ? 100 * wall / wall_planned : 0.0, differing[k].size());
    out << line;
  }
  out << "\nSimulated time and wall time are of the full-length sweep's total; the wall time "
         "takes each run's cost as even over its simulated time.\n";
  for (std::size_t k = 0; k < policies.size(); ++k) {
    if (differing[k].empty()) continue;
    out << "\nPolicy " << k + 1 << ", classes that differ:\n";
    for (const auto& d : differing[k]) out << "- " << d << "\n";
  }
}

}  // namespace amoeba::sweep
