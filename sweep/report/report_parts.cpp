#include "sweep/report/report_parts.hpp"

#include <unistd.h>

#include <cstdio>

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
  for (const std::string& kind : kinds) {
    RunPlotOptions o;
    o.kind = kind;
    o.run = run_h5;
    o.out = dir / (kind + ".png");
    o.python = python;
    try {
      plot_run(o);
      p.plots.push_back({kind, kind + ".png"});
    } catch (const std::exception& e) {
      // A frozen run has no flow; a short run may have too few snapshots for the analysis.
      std::fprintf(stderr, "report: %s: no %s plot (%s)\n", name.c_str(), kind.c_str(),
                   e.what());
    }
  }
  if (!movie) return p;
  for (const char* file : {"movie.mp4", "movie.gif"}) {
    RunPlotOptions o;
    o.kind = "movie";
    o.run = run_h5;
    o.out = dir / file;
    o.python = python;
    try {
      plot_run(o);
      p.movie = file;
      return p;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "report: %s: no %s (%s)\n", name.c_str(), file, e.what());
    }
  }
  return p;
}

}  // namespace amoeba::sweep
