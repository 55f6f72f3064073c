#include "sweep/report/report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli/command.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/report/label_page.hpp"
#include "sweep/report/plot.hpp"
#include "sweep/report/report_parts.hpp"
#include "sweep/report/run_plots.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStyle =
    "<style>body{font-family:sans-serif;margin:1.5em;max-width:1200px}"
    "table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #ccc;padding:2px 6px}"
    "th{background:#eee}img{max-width:100%}.plots img{max-width:48%;margin:1%}</style>";

struct ReportPoint {
  std::map<std::string, std::string> col;
  PointPictures drawn;
};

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
  if (!p.drawn.movie.empty()) out << "<h2>movie</h2>" << movie_html(p.drawn.movie);
  out << "<div class=\"plots\">";
  for (const auto& [label, f] : p.drawn.plots)
    out << "<a href=\"" << f << "\"><img src=\"" << f << "\" alt=\"" << label << "\"></a>";
  out << "</div></body></html>\n";
}

}  // namespace

int write_sweep_report(const ReportOptions& opt) {
  if (!fs::exists(opt.db)) throw InputError("--db: no database '" + opt.db.string() + "'");
  if (opt.label) return write_label_page(opt);
  PageFolder folder(opt.out);
  const fs::path& build = folder.path();
  Store store(opt.db, Database::Mode::ReadOnly);
  const std::vector<std::string> cols{"point_id", "profile",    "kC",         "k_sigma",
                                      "state",    "motility_class", "margin", "shape",
                                      "rd_pattern", "mean_speed", "reason"};
  const Table table = select_points(store.db(), cols, {});
  const fs::path runs = Store::runs_dir_for(opt.db);

  fs::create_directories(build / "points");
  PlotOptions pd;
  pd.db = opt.db;
  pd.out = build / "phase-diagram.png";
  pd.python = opt.python;
  pd.print_legend = false;
  const bool have_diagram = plot_phase_diagram(pd) == kExitOk;

  std::vector<ReportPoint> points;
  std::vector<PointToDraw> to_draw;
  std::vector<std::size_t> drawn_point;  // to_draw[k] is points[drawn_point[k]]
  for (const auto& row : table.rows) {
    ReportPoint p;
    for (std::size_t i = 0; i < cols.size(); ++i) p.col[cols[i]] = value_text(row[i], 4);
    const fs::path run_h5 = runs / p.col["point_id"] / "run.h5";
    if (fs::exists(run_h5)) {
      to_draw.push_back({p.col["point_id"], run_h5, build / "points" / p.col["point_id"]});
      drawn_point.push_back(points.size());
    }
    points.push_back(std::move(p));
  }
  const auto drawn = draw_points(to_draw, run_plot_kinds(), opt.movies, opt.python, opt.jobs);
  for (std::size_t k = 0; k < to_draw.size(); ++k) {
    ReportPoint& p = points[drawn_point[k]];
    p.drawn = drawn[k];
    write_point_page(p, to_draw[k].dir / "index.html");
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
      for (const auto& [label, f] : p.drawn.plots)
        html << "<a href=\"points/" << id << "/" << f << "\">" << label << "</a> ";
      if (!p.drawn.movie.empty())
        html << "<a href=\"points/" << id << "/" << p.drawn.movie << "\">movie</a>";
      html << "</td></tr>\n";
    }
    html << "</table></body></html>\n";
  }
  folder.commit();
  std::fprintf(stderr, "wrote %s (%zu points)\n", (folder.out() / "index.html").c_str(),
               points.size());
  return kExitOk;
}

}  // namespace amoeba::sweep
