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
  static const std::vector<std::string> kinds{"trajectory", "series",    "vacf",
                                              "timeline",   "kymograph", "flow"};
  return kinds;
}

namespace {

bool needs_analysis(const std::string& kind) {
  return kind == "vacf" || kind == "timeline";
}

// Why a picture of this kind cannot be written to `out` ("" when it can).
std::string refusal(const std::string& kind, const fs::path& out) {
  const auto& kinds = run_plot_kinds();
  const bool movie = kind == "movie";
  if (!movie && std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
    return "plot: unknown plot '" + kind +
           "' (phase-diagram, trajectory, series, vacf, timeline, kymograph, flow)";
  const std::string ext = out.extension().string();
  if (movie ? (ext != ".mp4" && ext != ".gif") : ext != ".png")
    return std::string("-o: must name a ") + (movie ? ".mp4 or .gif" : ".png") + " file, got '" +
           out.string() + "'";
  const fs::path folder = fs::absolute(out).parent_path();
  if (!fs::is_directory(folder)) return "-o: folder " + folder.string() + " does not exist";
  return "";
}

}  // namespace

std::vector<PictureOutcome> plot_run_pictures(const RunPlotOptions& opt,
                                              const std::vector<Picture>& pictures) {
  using Status = PictureOutcome::Status;
  std::vector<PictureOutcome> outcomes(pictures.size());
  const auto refuse = [&](std::size_t i, const std::string& why) {
    outcomes[i].status = Status::refused;
    outcomes[i].error = why;
  };
  // The request first, the run after: a bad request is named without reading anything.
  bool any = false;
  for (std::size_t i = 0; i < pictures.size(); ++i) {
    std::string why = refusal(pictures[i].kind, pictures[i].out);
    if (why.empty() && !(opt.fps > 0 && opt.fps <= 120)) why = "--fps: must be in (0, 120]";
    if (why.empty())
      any = true;
    else
      refuse(i, why);
  }
  if (!any) return outcomes;
  const auto refuse_rest = [&](const std::string& why) {
    for (std::size_t i = 0; i < pictures.size(); ++i)
      if (outcomes[i].error.empty()) refuse(i, why);
  };
  bool has_flow = false;
  std::string no_flow, analysis_json, no_analysis;
  try {
    const analysis::RunReader reader(opt.run.string());
    has_flow = reader.has_flow();
    if (!has_flow)
      no_flow = "plot flow: " + opt.run.string() +
                (reader.not_kept("vx") || reader.not_kept("vy")
                     ? ": " + reader.missing(reader.not_kept("vx") ? "vx" : "vy")
                     : " has no flow (a frozen-cell run)");
    if (std::any_of(pictures.begin(), pictures.end(),
                    [](const Picture& p) { return needs_analysis(p.kind); })) {
      try {
        analysis_json = analysis::analyze_run(opt.run.string()).to_json().dump();
      } catch (const InputError& e) {
        no_analysis = opt.run.string() + ": " + e.what();
      } catch (const h5::Error& e) {
        no_analysis = opt.run.string() + ": " + e.what();
      }
    }
  } catch (const InputError& e) {
    refuse_rest(opt.run.string() + ": " + e.what());
    return outcomes;
  } catch (const h5::Error& e) {
    refuse_rest(opt.run.string() + ": " + e.what());
    return outcomes;
  }

  nlohmann::json jobs = nlohmann::json::array();
  std::vector<std::size_t> drawn_by_script;  // jobs[k] is pictures[drawn_by_script[k]]
  for (std::size_t i = 0; i < pictures.size(); ++i) {
    const Picture& p = pictures[i];
    if (!outcomes[i].error.empty()) {
      continue;  // refused above
    } else if (p.kind == "flow" && !has_flow) {
      refuse(i, no_flow);
    } else if (needs_analysis(p.kind) && !no_analysis.empty()) {
      refuse(i, no_analysis);
    } else {
      jobs.push_back({{"kind", p.kind}, {"out", partial_picture(p.out).string()}});
      drawn_by_script.push_back(i);
    }
  }
  if (jobs.empty()) return outcomes;

  std::vector<std::string> args{fs::absolute(opt.run).string(), "@pictures.json", "--fps",
                                std::to_string(opt.fps)};
  std::vector<std::pair<std::string, std::string>> files{{"pictures.json", jobs.dump()}};
  if (!analysis_json.empty()) {
    files.push_back({"analysis.json", analysis_json});
    args.insert(args.end(), {"--analysis", "@analysis.json"});
  }
  if (opt.time) args.insert(args.end(), {"--time", std::to_string(*opt.time)});
  if (!opt.title.empty()) args.insert(args.end(), {"--title", opt.title});
  const ScriptResult r = run_python(opt.python, kRunPlotScript, files, args, 3600);
  nlohmann::json said = nlohmann::json::array();
  if (r.ok) {
    try {
      said = nlohmann::json::parse(r.out);
    } catch (const nlohmann::json::exception&) {
    }
  }
  for (std::size_t k = 0; k < drawn_by_script.size(); ++k) {
    const std::size_t i = drawn_by_script[k];
    PictureOutcome& o = outcomes[i];
    const bool reported = said.is_array() && k < said.size() && said[k].is_object();
    // A script that finished but whose report is unreadable: what it wrote is what it drew.
    const bool drawn = reported ? said[k].value("drawn", false)
                                : r.ok && fs::exists(partial_picture(pictures[i].out));
    if (place_picture(pictures[i].out, drawn)) {
      o.status = Status::drawn;
      o.facts =
          reported ? said[k].value("facts", nlohmann::json::object()) : nlohmann::json::object();
      continue;
    }
    o.status = Status::failed;
    o.error = !r.ok      ? r.error
              : drawn    ? "the script wrote no " + pictures[i].out.filename().string()
              : reported ? said[k].value("error", std::string("no reason given"))
                         : "the script reported nothing for it";
  }
  return outcomes;
}

nlohmann::json plot_run(const RunPlotOptions& opt) {
  const PictureOutcome o = plot_run_pictures(opt, {{opt.kind, opt.out}}).front();
  if (o.status == PictureOutcome::Status::refused) throw InputError(o.error);
  if (o.status == PictureOutcome::Status::failed)
    throw std::runtime_error("drawing " + opt.kind + " failed (" + o.error + ")");
  return o.facts;
}

}  // namespace amoeba::sweep
