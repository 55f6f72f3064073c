#include "sweep/plot.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <thread>

#include "amoeba/sweep_embedded.hpp"
#include "app/command.hpp"
#include "sweep/pool.hpp"
#include "sweep/query.hpp"
#include "sweep/scratch_dir.hpp"
#include "sweep/store.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;


int plot_phase_diagram(const PlotOptions& opt) {
  Store store(opt.db, Database::Mode::ReadOnly);
  const Table points = select_points(
      store.db(), {"point_id", "kC", "k_sigma", "profile", "state", "motility_class", "shape"}, {});
  ScratchDir scratch("amoeba-plot");
  const fs::path data = scratch.path / "points.json", script = scratch.path / "plot.py";
  std::ofstream(script) << kPlotScript;
  {
    std::ofstream out(data);
    write_json(out, points);
  }
  Pool pool;
  const fs::path log = scratch.path / "plot.log";
  pool.start(Job{"plot",
                 {opt.python.string(), script.string(), data.string(), fs::absolute(opt.out).string(),
                  opt.title},
                 scratch.path / "plot.stdout", log, 300});
  for (;;) {
    for (const auto& o : pool.poll()) {
      if (o.ok() && fs::exists(opt.out)) {
        std::fprintf(stderr, "wrote %s (%zu points)\n", opt.out.c_str(), points.rows.size());
        return kExitOk;
      }
      std::ifstream in(log);
      std::cerr << "plot failed (" << opt.python.string() << " " << o.describe() << "):\n"
                << std::string(std::istreambuf_iterator<char>(in), {});
      return kExitFailure;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace amoeba::sweep
