#include "sweep/report/report_parts.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "amoeba/sweep_embedded.hpp"
#include "amoeba/version.hpp"
#include "analysis/thresholds.hpp"
#include "input/fnv1a.hpp"
#include "input/input_error.hpp"
#include "sweep/report/run_plots.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string movie_html(const std::string& file) {
  const std::string f = html_escape(file);
  if (file.ends_with(".mp4"))
    return "<video controls width=\"480\" src=\"" + f + "\"></video><p><a href=\"" + f + "\">" + f +
           "</a></p>";
  return "<img src=\"" + f + "\" alt=\"movie\">";
}

PageFolder::PageFolder(const fs::path& out) : out_(fs::absolute(out).lexically_normal()) {
  if (!fs::is_directory(out_.parent_path()))
    throw InputError("-o: folder " + out_.parent_path().string() + " does not exist");
  if (fs::exists(out_) && !(fs::is_directory(out_) && fs::exists(out_ / "index.html")))
    throw InputError("-o: " + out_.string() +
                     " exists and is not a report (no index.html); not "
                     "replacing it");
  build_ = out_.parent_path() /
           ("." + out_.filename().string() + ".partial-" + std::to_string(getpid()));
  fs::remove_all(build_);
  fs::create_directories(build_);
}

PageFolder::~PageFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(build_, ec);
}

void PageFolder::commit() {
  // The old page goes only once the new one is whole.
  fs::remove_all(out_);
  fs::rename(build_, out_);
  committed_ = true;
}

PointPictures draw_point(const std::string& name, const fs::path& run_h5, const fs::path& dir,
                         const std::vector<std::string>& kinds, bool movie,
                         const fs::path& python) {
  PointPictures p;
  fs::create_directories(dir);
  RunPlotOptions o;
  o.run = run_h5;
  o.python = python;
  std::vector<Picture> pictures;
  for (const std::string& kind : kinds) pictures.push_back({kind, dir / (kind + ".png")});
  if (movie) pictures.push_back({"movie", dir / "movie.mp4"});
  auto outcomes = plot_run_pictures(o, pictures);
  // Without ffmpeg (or when it fails) the movie is a gif.
  if (movie && outcomes.back().status != PictureOutcome::Status::drawn) {
    std::fprintf(stderr, "report: %s: no movie.mp4 (%s)\n", name.c_str(),
                 outcomes.back().error.c_str());
    pictures.back().out = dir / "movie.gif";
    outcomes.back() = plot_run_pictures(o, {pictures.back()}).front();
  }
  for (std::size_t i = 0; i < pictures.size(); ++i) {
    const std::string file = pictures[i].out.filename().string();
    if (outcomes[i].status == PictureOutcome::Status::failed) p.complete = false;
    if (outcomes[i].status != PictureOutcome::Status::drawn) {
      // A frozen run has no flow; a short run may have too few snapshots for the analysis.
      std::fprintf(stderr, "report: %s: no %s (%s)\n", name.c_str(), file.c_str(),
                   outcomes[i].error.c_str());
    } else if (pictures[i].kind == "movie") {
      p.movie = file;
    } else {
      p.plots.push_back({pictures[i].kind, file});
    }
  }
  return p;
}

namespace {

constexpr const char* kDrawnFile = "pictures.json";  // what a point folder holds, and from what

// What a point's pictures were drawn from: the run file (size, modification time), the kinds,
// the movie or not, and the scripts that draw them.
nlohmann::json drawn_from(const fs::path& run_h5, const std::vector<std::string>& kinds, bool movie,
                          const fs::path& python) {
  static const std::uint64_t scripts =
      fnv1a64(std::string(kRunPlotScript) + kFigureCheckModule + kClassStyleModule);
  const auto written = fs::last_write_time(run_h5).time_since_epoch();
  return {{"run_bytes", fs::file_size(run_h5)},
          {"run_written_ns", std::chrono::duration_cast<std::chrono::nanoseconds>(written).count()},
          {"kinds", kinds},
          {"movie", movie},
          {"scripts", scripts},
          {"python", python.string()},
          // vacf and timeline draw the analysis, which is this build's C++
          {"build", std::string(kGitDescribe) + " (" + kBuildFlags + ")"},
          {"classifier", analysis::kClassifierVersion}};
}

// The earlier pictures of a point, hard-linked into its new folder, if they were drawn from
// what the new ones would be.
std::optional<PointPictures> take_over(const PointToDraw& point, const nlohmann::json& from) {
  std::error_code ec;
  const fs::path record = point.earlier / kDrawnFile;
  if (point.earlier.empty() || !fs::exists(record, ec)) return std::nullopt;
  nlohmann::json earlier;
  try {
    earlier = nlohmann::json::parse(std::ifstream(record));
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  if (!earlier.is_object() || earlier.value("from", nlohmann::json()) != from) return std::nullopt;
  PointPictures p;
  std::vector<std::string> files{kDrawnFile};
  try {
    for (const auto& plot : earlier.at("plots"))
      p.plots.push_back({plot.at(0).get<std::string>(), plot.at(1).get<std::string>()});
    p.movie = earlier.at("movie").get<std::string>();
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  for (const auto& [kind, file] : p.plots) files.push_back(file);
  if (!p.movie.empty()) files.push_back(p.movie);
  for (const auto& f : files)
    if (f.find('/') != std::string::npos || !fs::is_regular_file(point.earlier / f, ec))
      return std::nullopt;
  // Only the pictures and their record are linked: what is written into the new folder (its
  // page) must be a file of its own, or the earlier report would change before it is replaced.
  fs::create_directories(point.dir);
  for (const auto& f : files) {
    fs::create_hard_link(point.earlier / f, point.dir / f, ec);
    if (ec) fs::copy_file(point.earlier / f, point.dir / f);
  }
  return p;
}

void record_drawn(const PointToDraw& point, const PointPictures& p, const nlohmann::json& from) {
  if (!p.complete) return;  // drawn again next time
  nlohmann::json plots = nlohmann::json::array();
  for (const auto& [kind, file] : p.plots) plots.push_back({kind, file});
  std::ofstream(point.dir / kDrawnFile)
      << nlohmann::json{{"from", from}, {"plots", plots}, {"movie", p.movie}}.dump();
}

}  // namespace

std::vector<PointPictures> draw_points(const std::vector<PointToDraw>& points,
                                       const std::vector<std::string>& kinds, bool movie,
                                       const fs::path& python, int jobs) {
  std::vector<PointPictures> drawn(points.size());
  std::atomic<std::size_t> next{0}, taken{0};
  std::exception_ptr failure;
  std::mutex failure_lock;
  const auto work = [&] {
    for (std::size_t i; (i = next++) < points.size();) {
      try {
        const nlohmann::json from = drawn_from(points[i].run_h5, kinds, movie, python);
        if (auto earlier = take_over(points[i], from)) {
          drawn[i] = std::move(*earlier);
          ++taken;
          continue;
        }
        drawn[i] =
            draw_point(points[i].name, points[i].run_h5, points[i].dir, kinds, movie, python);
        record_drawn(points[i], drawn[i], from);
      } catch (const std::exception& e) {
        // This point's pictures (a fork refused, a file that cannot be renamed): the report
        // goes on without them.
        std::fprintf(stderr, "report: %s: no pictures (%s)\n", points[i].name.c_str(), e.what());
        drawn[i] = PointPictures{};
        drawn[i].complete = false;
      } catch (...) {
        const std::lock_guard<std::mutex> hold(failure_lock);
        if (!failure) failure = std::current_exception();
        next = points.size();  // the others stop after their point
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(std::max(jobs, 1), points.size());
  std::vector<std::thread> pool;
  try {
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // No more threads to be had: those started and this one share the points.
  }
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (taken)
    std::fprintf(stderr, "report: %zu of %zu points' pictures taken over from the earlier page\n",
                 taken.load(), points.size());
  return drawn;
}

}  // namespace amoeba::sweep
