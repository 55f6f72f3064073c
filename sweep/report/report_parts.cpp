#include "sweep/report/report_parts.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "input/input_error.hpp"
#include "sweep/report/run_plots.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string movie_html(const std::string& file) {
  const std::string f = html_escape(file);
  if (file.ends_with(".mp4"))
    return "<video controls width=\"480\" src=\"" + f + "\"></video><p><a href=\"" + f +
           "\">" + f + "</a></p>";
  return "<img src=\"" + f + "\" alt=\"movie\">";
}

PageFolder::PageFolder(const fs::path& out) : out_(fs::absolute(out).lexically_normal()) {
  if (!fs::is_directory(out_.parent_path()))
    throw InputError("-o: folder " + out_.parent_path().string() + " does not exist");
  if (fs::exists(out_) && !(fs::is_directory(out_) && fs::exists(out_ / "index.html")))
    throw InputError("-o: " + out_.string() + " exists and is not a report (no index.html); not "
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

std::vector<PointPictures> draw_points(const std::vector<PointToDraw>& points,
                                       const std::vector<std::string>& kinds, bool movie,
                                       const fs::path& python, int jobs) {
  std::vector<PointPictures> drawn(points.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_lock;
  const auto work = [&] {
    for (std::size_t i; (i = next++) < points.size();) {
      try {
        drawn[i] = draw_point(points[i].name, points[i].run_h5, points[i].dir, kinds, movie,
                              python);
      } catch (...) {
        const std::lock_guard<std::mutex> hold(failure_lock);
        if (!failure) failure = std::current_exception();
        next = points.size();  // the others stop after their point
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(std::max(jobs, 1), points.size());
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return drawn;
}

}  // namespace amoeba::sweep
