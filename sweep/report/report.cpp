#include "sweep/report/report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "cli/command.hpp"
#include "sweep/plan/plan.hpp"
#include "sweep/report/compare_page.hpp"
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
    "<style>body{font-family:sans-serif;margin:1.5em;max-width:1440px}"
    "table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #ccc;padding:2px 6px}"
    "th{background:#eee}img{max-width:100%}.plots img{max-width:48%;margin:1%}"
    ".diagram{overflow-x:auto}.diagram img{max-width:none}</style>";

// Sorting by a column's head (numbers as numbers, a missing value last) and filtering by words
// and class, in the page itself: plain JavaScript, nothing to fetch.
constexpr const char* kTableScript = R"(<script>
(() => {
  const table = document.getElementById('points');
  const body = table.tBodies[0], heads = table.tHead.rows[0].cells;
  const value = (row, i) => {
    const t = row.cells[i].textContent.trim();
    return /^[-+]?[0-9.]+(e[-+]?[0-9]+)?$/i.test(t) ? parseFloat(t) : t;
  };
  const order = (x, y) => {
    const nx = typeof x === 'number', ny = typeof y === 'number';
    if (nx && ny) return x - y;
    if (nx !== ny) return nx ? -1 : 1;
    return x.localeCompare(y);
  };
  let column = -1, ascending = true;
  for (let i = 0; i < heads.length; ++i) {
    heads[i].style.cursor = 'pointer';
    heads[i].addEventListener('click', () => {
      ascending = column === i ? !ascending : true;
      column = i;
      const rows = Array.from(body.rows);
      rows.sort((a, b) => (ascending ? 1 : -1) * order(value(a, i), value(b, i)));
      for (const r of rows) body.appendChild(r);
      for (const h of heads) h.removeAttribute('aria-sort');
      heads[i].setAttribute('aria-sort', ascending ? 'ascending' : 'descending');
    });
  }
  const words = document.getElementById('filter'), cls = document.getElementById('class-filter');
  const apply = () => {
    const w = words.value.trim().toLowerCase().split(/\s+/).filter(x => x);
    let shown = 0;
    for (const r of body.rows) {
      const text = r.textContent.toLowerCase();
      r.hidden = !(w.every(x => text.includes(x)) && (!cls.value || r.dataset.class === cls.value));
      if (!r.hidden) ++shown;
    }
    document.getElementById('shown').textContent = shown;
  };
  words.addEventListener('input', apply);
  cls.addEventListener('change', apply);
  const link = document.getElementById('compare');
  body.addEventListener('change', () => {
    const ticked = Array.from(body.querySelectorAll('input.tick:checked')).map(x => x.value);
    link.href = 'compare.html' + (ticked.length ? '?points=' + ticked.join(',') : '');
  });
})();
</script>)";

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

// What a point is, in one line: start, couplings, class (margin), speed.
std::string caption(const ReportPoint& p) {
  return p.col.at("profile") + ", kC = " + p.col.at("kC") + ", k_sigma = " + p.col.at("k_sigma") +
         ": " + p.col.at("motility_class") + " (margin " + p.col.at("margin") + "), " +
         p.col.at("mean_speed") + " um/s";
}

// The phase diagram with an image map: each marker a link to its point's page, its class,
// margin and speed on hover. Shown at its own size (the map's coordinates are its pixels).
void write_diagram(std::ostream& html, const nlohmann::json& facts,
                   const std::vector<ReportPoint>& points) {
  std::map<std::string, const ReportPoint*> by_id;
  for (const auto& p : points) by_id[p.col.at("point_id")] = &p;
  const auto size = facts.value("picture_size", nlohmann::json::array());
  html << "<div class=\"diagram\"><img src=\"phase-diagram.png\" alt=\"phase diagram\" "
          "usemap=\"#diagram\"";
  if (size.size() == 2) html << " width=\"" << size[0] << "\" height=\"" << size[1] << "\"";
  html << "><map name=\"diagram\">";
  for (const auto& m : facts.value("markers", nlohmann::json::array())) {
    if (!m.is_object() || !m.value("point_id", nlohmann::json()).is_string()) continue;
    const auto it = by_id.find(m["point_id"].get<std::string>());
    if (it == by_id.end()) continue;
    const ReportPoint& p = *it->second;
    const std::string id = html_escape(p.col.at("point_id"));
    const std::string hover = html_escape(caption(p));
    html << "<area shape=\"circle\" coords=\"" << std::lround(m.value("x", 0.0)) << ","
         << std::lround(m.value("y", 0.0)) << "," << std::lround(m.value("r", 4.0))
         << "\" data-point=\"" << id << "\" title=\"" << hover << "\" alt=\"" << hover << "\"";
    if (!p.drawn.plots.empty() || !p.drawn.movie.empty())
      html << " href=\"points/" << id << "/index.html\"";
    html << ">";
  }
  html << "</map></div>\n";
}

// Every point, one row each; a row's class is also its data-class, for the class filter.
void write_table(std::ostream& html, const std::vector<ReportPoint>& points,
                 const fs::path& build) {
  std::set<std::string> classes;
  for (const auto& p : points) classes.insert(p.col.at("motility_class"));
  html << "<p><label>show rows holding <input id=\"filter\" type=\"search\" "
          "placeholder=\"words, e.g. rotation oval\"></label> <label>class <select "
          "id=\"class-filter\"><option value=\"\">any</option>";
  for (const auto& c : classes)
    html << "<option value=\"" << html_escape(c) << "\">" << html_escape(c) << "</option>";
  html << "</select></label> <span id=\"shown\">" << points.size() << "</span> shown; "
       << "<a id=\"compare\" href=\"compare.html\">compare the ticked points side by side</a>"
       << "</p><table "
          "id=\"points\"><thead><tr><th>tick</th><th>point</th><th>profile</th><th>kC</th>"
          "<th>k_sigma</th><th>state</th><th>class</th><th>margin</th><th>shape</th>"
          "<th>RD pattern</th><th>speed um/s</th><th>plots</th></tr></thead><tbody>\n";
  for (const ReportPoint& p : points) {
    const std::string id = html_escape(p.col.at("point_id"));
    const bool page = fs::exists(build / "points" / p.col.at("point_id") / "index.html");
    html << "<tr data-class=\"" << html_escape(p.col.at("motility_class")) << "\"><td>"
         << (page ? "<input type=\"checkbox\" class=\"tick\" value=\"" + id + "\">" : "")
         << "</td><td>" << (page ? "<a href=\"points/" + id + "/index.html\">" + id + "</a>" : id)
         << "</td>";
    for (const char* k : {"profile", "kC", "k_sigma", "state", "motility_class", "margin", "shape",
                          "rd_pattern", "mean_speed"})
      html << "<td>" << html_escape(p.col.at(k)) << "</td>";
    html << "<td>";
    for (const auto& [label, f] : p.drawn.plots)
      html << "<a href=\"points/" << id << "/" << f << "\">" << label << "</a> ";
    if (!p.drawn.movie.empty())
      html << "<a href=\"points/" << id << "/" << p.drawn.movie << "\">movie</a>";
    html << "</td></tr>\n";
  }
  html << "</tbody></table>\n";
}

}  // namespace

int write_sweep_report(const ReportOptions& opt) {
  if (!fs::exists(opt.db)) throw InputError("--db: no database '" + opt.db.string() + "'");
  if (opt.label) return write_label_page(opt);
  PageFolder folder(opt.out);
  const fs::path& build = folder.path();
  Store store(opt.db, Database::Mode::ReadOnly);
  const std::vector<std::string> cols{"point_id",   "profile",        "kC",     "k_sigma",
                                      "state",      "motility_class", "margin", "shape",
                                      "rd_pattern", "mean_speed",     "reason"};
  const Table table = select_points(store.db(), cols, {});
  const fs::path runs = Store::runs_dir_for(opt.db);

  fs::create_directories(build / "points");
  PlotOptions pd;
  pd.db = opt.db;
  pd.out = build / "phase-diagram.png";
  pd.python = opt.python;
  pd.print_legend = false;
  nlohmann::json diagram;
  const bool have_diagram = plot_phase_diagram(pd, &diagram) == kExitOk;

  std::vector<ReportPoint> points;
  std::vector<PointToDraw> to_draw;
  std::vector<std::size_t> drawn_point;  // to_draw[k] is points[drawn_point[k]]
  for (const auto& row : table.rows) {
    ReportPoint p;
    for (std::size_t i = 0; i < cols.size(); ++i) p.col[cols[i]] = value_text(row[i], 4);
    const fs::path run_h5 = runs / p.col["point_id"] / "run.h5";
    if (fs::exists(run_h5)) {
      to_draw.push_back({p.col["point_id"], run_h5, build / "points" / p.col["point_id"],
                         folder.out() / "points" / p.col["point_id"]});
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
         << "</h1><p>" << points.size() << " points. Each marker of the diagram and each row "
         << "links to the point's page (its plots and movie); a click on a column's head sorts "
         << "the table by it.</p>";
    if (have_diagram) write_diagram(html, diagram, points);
    write_table(html, points, build);
    html << kTableScript << "</body></html>\n";
  }
  std::vector<ComparedPoint> compared;
  for (const ReportPoint& p : points) {
    ComparedPoint c{p.col.at("point_id"), caption(p), {}};
    for (const auto& kind : compared_plot_kinds())
      for (const auto& [label, f] : p.drawn.plots)
        if (label == kind) c.pictures.push_back(f);
    if (!c.pictures.empty()) compared.push_back(std::move(c));
  }
  write_compare_page(build / "compare.html", compared);
  folder.commit();
  std::fprintf(stderr, "wrote %s (%zu points)\n", (folder.out() / "index.html").c_str(),
               points.size());
  return kExitOk;
}

}  // namespace amoeba::sweep
