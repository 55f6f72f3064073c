#include "sweep/report/plot.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "amoeba/sweep_embedded.hpp"
#include "cli/command.hpp"
#include "sweep/process/python_script.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

int plot_phase_diagram(const PlotOptions& opt, nlohmann::json* facts) {
  Store store(opt.db, Database::Mode::ReadOnly);
  const Table points = select_points(store.db(),
                                     {"point_id", "kC", "k_sigma", "profile", "preset", "state",
                                      "motility_class", "shape", "analysis_json"},
                                     {});
  // The title names the sweep: as `amoeba sweep` recorded it, else the database's file name.
  const auto summary = store.sweep_summary();
  const std::string sweep = summary ? (*summary)[0] : opt.db.stem().string();
  std::ostringstream data, cells;
  write_json(data, points);
  write_json(cells, class_frequencies(store.db()));
  const ScriptResult r = draw_picture(
      opt.python, kPlotScript, {{"points.json", data.str()}, {"cells.json", cells.str()}},
      {"@points.json", "@cells.json", "@picture", opt.title, sweep}, opt.out, 300);
  if (r.ok) {
    nlohmann::json said = nlohmann::json::object();
    try {
      said = nlohmann::json::parse(r.out);
    } catch (const nlohmann::json::exception&) {
    }
    if (opt.print_legend) {
      // The markers' pixels are for pages that link them (the report), not for a reader.
      nlohmann::json shown = said;
      if (shown.is_object()) shown.erase("markers");
      std::printf("%s\n", shown.dump().c_str());
    }
    if (facts) *facts = std::move(said);
    std::fprintf(stderr, "wrote %s (%zu points)\n", opt.out.c_str(), points.rows.size());
    return kExitOk;
  }
  std::cerr << "plot failed (" << r.error << ")\n";
  return kExitFailure;
}

}  // namespace amoeba::sweep
