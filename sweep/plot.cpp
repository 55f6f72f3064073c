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
#include "sweep/store.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

namespace {
// A private scratch folder, removed however the function returns.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string templ = (fs::temp_directory_path() / "amoeba-plot-XXXXXX").string();
    if (!mkdtemp(templ.data())) throw std::runtime_error("cannot create a temporary folder");
    path = templ;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};
}  // namespace

int plot_phase_diagram(const PlotOptions& opt) {
  Store store(opt.db, Database::Mode::ReadOnly);
  const Table points = select_points(
      store.db(), {"point_id", "kC", "k_sigma", "profile", "state", "motility_class", "shape"}, {});
  ScratchDir scratch;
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
