#include "sweep/report/plot_chemotaxis.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <iostream>

#include <nlohmann/json.hpp>

#include "amoeba/sweep_embedded.hpp"
#include "cli/command.hpp"
#include "input/format.hpp"
#include "input/input_error.hpp"
#include "sweep/process/python_script.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

int plot_chemotaxis(const ChemotaxisPlotOptions& opt) {
  // What the figure measures against is checked here, so that a wrong database is bad input
  // (exit 2, by name) and not a failed drawing.
  {
    Store store(opt.db, Database::Mode::ReadOnly);
    const Table t = select_points(store.db(), {"point_id", "axes_json", "t_reached"},
                                  {{"state", to_string(PointState::Finished)}});
    if (t.rows.empty()) throw InputError("--db: '" + opt.db.string() + "' has no finished point");
    int references = 0;
    double shortest = std::numeric_limits<double>::infinity();
    for (const auto& row : t.rows) {
      const auto axes = nlohmann::json::parse(value_text(row[1]), nullptr, false);
      if (!axes.is_object() || !axes.contains("/effects/chemotaxis/g") ||
          !axes["/effects/chemotaxis/g"].is_number())
        throw InputError("--db: point " + value_text(row[0]) +
                         " has no axis /effects/chemotaxis/g (not a sweep over the cue steepness)");
      references += axes["/effects/chemotaxis/g"].get<double>() == 0;
      if (const auto* reached = std::get_if<double>(&row[2]))
        shortest = std::min(shortest, *reached);
    }
    if (references == 0)
      throw InputError("--db: no point at g = 0 to measure the deflection against");
    if (references > 1)
      throw InputError("--db: " + std::to_string(references) +
                       " points at g = 0; the deflection is measured against one run");
    // The running average must leave a velocity series to read.
    if (!(opt.smooth < 0.5 * shortest))
      throw InputError("--smooth: must be below half the shortest run (" + format_number(shortest) +
                       " s), got " + format_number(opt.smooth));
  }
  const ScriptResult r =
      draw_picture(opt.python, kChemotaxisPlotScript, {},
                   {"--db", fs::absolute(opt.db).string(), "-o", "@picture", "--within",
                    format_number(opt.within, 17), "--smooth", format_number(opt.smooth, 17)},
                   opt.out, 300);
  if (r.ok) {
    std::fputs(r.out.c_str(), stdout);
    std::fprintf(stderr, "wrote %s\n", opt.out.c_str());
    return kExitOk;
  }
  std::cerr << "plot failed (" << r.error << ")\n";
  return kExitFailure;
}

}  // namespace amoeba::sweep
