#include "sweep/report/report.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli/command.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/report/plot.hpp"
#include "sweep/report/run_plots.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

namespace {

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

constexpr const char* kStyle =
    "<style>body{font-family:sans-serif;margin:1.5em;max-width:1200px}"
    "table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #ccc;padding:2px 6px}"
    "th{background:#eee}img{max-width:100%}.plots img{max-width:48%;margin:1%}</style>";

struct ReportPoint {
  std::map<std::string, std::string> col;
  std::vector<std::pair<std::string, std::string>> pictures;  // {label, file}
  std::string movie;                                          // file, or empty
};

// The plots and movie of one point into `dir`; what could not be drawn is named on stderr.
void draw_point(ReportPoint& p, const fs::path& run_h5, const fs::path& dir,
                const ReportOptions& opt) {
  fs::create_directories(dir);
  for (const std::string& kind : run_plot_kinds()) {
    RunPlotOptions o;
    o.kind = kind;
    o.run = run_h5;
    o.out = dir / (kind + ".png");
    o.python = opt.python;
    try {
      plot_run(o);
      p.pictures.push_back({kind, kind + ".png"});
    } catch (const std::exception& e) {
      // A frozen run has no flow; a short run may have too few snapshots for the analysis.
      std::fprintf(stderr, "report: %s: no %s plot (%s)\n", p.col["point_id"].c_str(),
                   kind.c_str(), e.what());
    }
  }
  if (!opt.movies) return;
  for (const char* name : {"movie.mp4", "movie.gif"}) {
    RunPlotOptions o;
    o.kind = "movie";
    o.run = run_h5;
    o.out = dir / name;
    o.python = opt.python;
    try {
      plot_run(o);
      p.movie = name;
      return;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "report: %s: no %s (%s)\n", p.col["point_id"].c_str(), name,
                   e.what());
    }
  }
}

void write_point_page(const ReportPoint& p, const fs::path& file) {
  std::ofstream out(file);
  const auto get = [&](const char* k) { return html_escape(p.col.at(k)); };
  out << "<!doctype html><html><head><meta charset=\"utf-8\"><title>point " << get("point_id")
      << "</title>" << kStyle << "</head><body><p><a href=\"../../index.html\">back to the "
      << "sweep</a></p><h1>" << get("profile") << ", kC = " << get("kC")
      << ", k_sigma = " << get("k_sigma") << "</h1><p>class <b>" << get("motility_class")
      << "</b> (margin " << get("margin") << "), shape " << get("shape") << ", RD pattern "
      << get("rd_pattern") << ", mean speed " << get("mean_speed") << " um/s; state "
      << get("state") << "</p>";
  if (!p.movie.empty()) {
    if (p.movie.ends_with(".mp4"))
      out << "<h2>movie</h2><video controls width=\"480\" src=\"" << p.movie << "\"></video>"
          << "<p><a href=\"" << p.movie << "\">" << p.movie << "</a></p>";
    else
      out << "<h2>movie</h2><img src=\"" << p.movie << "\" alt=\"movie\">";
  }
  out << "<div class=\"plots\">";
  for (const auto& [label, f] : p.pictures)
    out << "<a href=\"" << f << "\"><img src=\"" << f << "\" alt=\"" << label << "\"></a>";
  out << "</div></body></html>\n";
}

}  // namespace

int write_sweep_report(const ReportOptions& opt) {
  if (!fs::exists(opt.db)) throw InputError("--db: no database '" + opt.db.string() + "'");
  const fs::path out = fs::absolute(opt.out).lexically_normal();
  if (!fs::is_directory(out.parent_path()))
    throw InputError("-o: folder " + out.parent_path().string() + " does not exist");
  if (fs::exists(out) && !(fs::is_directory(out) && fs::exists(out / "index.html")))
    throw InputError("-o: " + out.string() + " exists and is not a report (no index.html); not "
                   "replacing it");
  Store store(opt.db, Database::Mode::ReadOnly);
  const std::vector<std::string> cols{"point_id", "profile",    "kC",         "k_sigma",
                                      "state",    "motility_class", "margin", "shape",
                                      "rd_pattern", "mean_speed", "reason"};
  const Table table = select_points(store.db(), cols, {});
  const fs::path runs = Store::runs_dir_for(opt.db);

  const fs::path build = out.parent_path() / ("." + out.filename().string() + ".partial-" +
                                              std::to_string(getpid()));
  fs::remove_all(build);
  fs::create_directories(build / "points");
  struct RemoveUnlessMoved {  // a failure leaves no half report behind
    const fs::path& dir;
    ~RemoveUnlessMoved() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{build};
  PlotOptions pd;
  pd.db = opt.db;
  pd.out = build / "phase-diagram.png";
  pd.python = opt.python;
  pd.print_legend = false;
  const bool have_diagram = plot_phase_diagram(pd) == kExitOk;

  std::vector<ReportPoint> points;
  for (const auto& row : table.rows) {
    ReportPoint p;
    for (std::size_t i = 0; i < cols.size(); ++i) p.col[cols[i]] = value_text(row[i], 4);
    const fs::path run_h5 = runs / p.col["point_id"] / "run.h5";
    if (fs::exists(run_h5)) {
      const fs::path dir = build / "points" / p.col["point_id"];
      draw_point(p, run_h5, dir, opt);
      write_point_page(p, dir / "index.html");
    }
    points.push_back(std::move(p));
  }

  {
    std::ofstream html(build / "index.html");
    html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>sweep report</title>"
         << kStyle << "</head><body><h1>Sweep " << html_escape(opt.db.filename().string())
         << "</h1><p>" << points.size() << " points. Each row links to the point's page (its "
         << "plots and movie).</p>";
    if (have_diagram) html << "<img src=\"phase-diagram.png\" alt=\"phase diagram\">";
    html << "<table><tr><th>point</th><th>profile</th><th>kC</th><th>k_sigma</th><th>state</th>"
            "<th>class</th><th>margin</th><th>shape</th><th>RD pattern</th><th>speed um/s</th>"
            "<th>plots</th></tr>\n";
    for (const ReportPoint& p : points) {
      const std::string id = html_escape(p.col.at("point_id"));
      const bool page = fs::exists(build / "points" / p.col.at("point_id") / "index.html");
      html << "<tr><td>"
           << (page ? "<a href=\"points/" + id + "/index.html\">" + id + "</a>" : id) << "</td>";
      for (const char* k : {"profile", "kC", "k_sigma", "state", "motility_class", "margin",
                            "shape", "rd_pattern", "mean_speed"})
        html << "<td>" << html_escape(p.col.at(k)) << "</td>";
      html << "<td>";
      for (const auto& [label, f] : p.pictures)
        html << "<a href=\"points/" << id << "/" << f << "\">" << label << "</a> ";
      if (!p.movie.empty()) html << "<a href=\"points/" << id << "/" << p.movie << "\">movie</a>";
      html << "</td></tr>\n";
    }
    html << "</table></body></html>\n";
  }
  // Into place: the old report goes only once the new one is whole.
  fs::remove_all(out);
  fs::rename(build, out);
  std::fprintf(stderr, "wrote %s (%zu points)\n", (out / "index.html").c_str(), points.size());
  return kExitOk;
}

}  // namespace amoeba::sweep
