#include "sweep/report/run_plots.hpp"

#include <algorithm>

#include "amoeba/sweep_embedded.hpp"
#include "analysis/analyze.hpp"
#include "analysis/run_reader.hpp"
#include "input/input_error.hpp"
#include "io/h5.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/process/python_script.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

const std::vector<std::string>& run_plot_kinds() {
  static const std::vector<std::string> kinds{"trajectory", "series", "vacf", "timeline",
                                              "kymograph", "flow"};
  return kinds;
}

nlohmann::json plot_run(const RunPlotOptions& opt) {
  const auto& kinds = run_plot_kinds();
  const bool movie = opt.kind == "movie";
  if (!movie && std::find(kinds.begin(), kinds.end(), opt.kind) == kinds.end())
    throw InputError("plot: unknown plot '" + opt.kind +
                   "' (phase-diagram, trajectory, series, vacf, kymograph, flow)");
  const std::string ext = opt.out.extension().string();
  if (movie ? (ext != ".mp4" && ext != ".gif") : ext != ".png")
    throw InputError(std::string("-o: must name a ") + (movie ? ".mp4 or .gif" : ".png") +
                   " file, got '" + opt.out.string() + "'");
  const fs::path folder = fs::absolute(opt.out).parent_path();
  if (!fs::is_directory(folder))
    throw InputError("-o: folder " + folder.string() + " does not exist");
  if (!(opt.fps > 0 && opt.fps <= 120)) throw InputError("--fps: must be in (0, 120]");

  std::string analysis_json;
  try {
    const analysis::RunReader reader(opt.run.string());
    if (opt.kind == "flow" && !reader.has_flow())
      throw InputError("plot flow: " + opt.run.string() +
                     (reader.not_kept("vx") || reader.not_kept("vy")
                          ? ": " + reader.missing(reader.not_kept("vx") ? "vx" : "vy")
                          : " has no flow (a frozen-cell run)"));
    if (opt.kind == "vacf" || opt.kind == "timeline")
      analysis_json = analysis::analyze_run(opt.run.string()).to_json().dump();
  } catch (const InputError& e) {
    throw InputError(opt.run.string() + ": " + e.what());
  } catch (const h5::Error& e) {
    throw InputError(opt.run.string() + ": " + e.what());
  }

  std::vector<std::string> args{opt.kind, fs::absolute(opt.run).string(), "@picture",
                                "--fps", std::to_string(opt.fps)};
  std::vector<std::pair<std::string, std::string>> files;
  if (!analysis_json.empty()) {
    files.push_back({"analysis.json", analysis_json});
    args.insert(args.end(), {"--analysis", "@analysis.json"});
  }
  if (opt.time) args.insert(args.end(), {"--time", std::to_string(*opt.time)});
  if (!opt.title.empty()) args.insert(args.end(), {"--title", opt.title});
  const ScriptResult r = draw_picture(opt.python, kRunPlotScript, files, args, opt.out, 3600);
  if (!r.ok) throw std::runtime_error("drawing " + opt.kind + " failed (" + r.error + ")");
  try {
    return nlohmann::json::parse(r.out);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json::object();
  }
}

}  // namespace amoeba::sweep
