#include "sweep/report/plot_rd_period.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "amoeba/sweep_embedded.hpp"
#include "analysis/analyze.hpp"
#include "cli/command.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/process/python_script.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

double number(const Value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return NAN;
}

}  // namespace

int plot_rd_period(const RdPeriodOptions& opt) {
  Store store(opt.db, Database::Mode::ReadOnly);
  const Table t = select_points(store.db(), {"kC", "k_sigma", "profile", "run_dir", "sim_end"},
                                {{"state", to_string(PointState::Finished)}});
  json points = json::array();
  double end = 0;
  for (const auto& row : t.rows) {
    const double kC = number(row[0]), sim_end = number(row[4]);
    if (opt.kC && !(std::abs(kC - *opt.kC) <= 1e-12 * std::max(1.0, std::abs(kC)))) continue;
    if (!(sim_end > opt.from)) continue;  // the run does not reach the window
    analysis::Thresholds th;
    th.window = sim_end - opt.from;
    const auto r = analysis::analyze_run((fs::path(value_text(row[3])) / "run.h5").string(), th);
    points.push_back({{"kC", kC},
                      {"k_sigma", number(row[1])},
                      {"profile", value_text(row[2])},
                      {"pattern", r.rd.kind},
                      {"period", r.rd.period ? json(*r.rd.period) : json(nullptr)}});
    end = std::max(end, sim_end);
  }
  if (points.empty())
    throw InputError("--from: no finished point" + std::string(opt.kC ? " at that --kC" : "") +
                     " runs past " + value_text(Value{opt.from}) + " s");
  const json doc{{"points", points}, {"window", {opt.from, end}}};
  const ScriptResult r =
      draw_picture(opt.python, kRdPeriodPlotScript, {{"points.json", doc.dump()}},
                   {"@points.json", "@picture", opt.title}, opt.out, 300);
  if (r.ok) {
    std::fputs(r.out.c_str(), stdout);
    std::fprintf(stderr, "wrote %s (%zu points)\n", opt.out.c_str(), points.size());
    return kExitOk;
  }
  std::cerr << "plot failed (" << r.error << ")\n";
  return kExitFailure;
}

}  // namespace amoeba::sweep
