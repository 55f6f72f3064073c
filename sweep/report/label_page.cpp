#include "sweep/report/label_page.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

#include "cli/command.hpp"
#include "sweep/labels/labels.hpp"
#include "sweep/report/report_parts.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;

namespace {

// The run plots a labeller sees: the path with the cell's contours along it (the shape) and
// the kymograph of the cortex activator; the series and VACF plots show computed numbers.
const std::vector<std::string>& label_plot_kinds() {
  static const std::vector<std::string> kinds{"trajectory", "kymograph"};
  return kinds;
}

constexpr const char* kHead =
    "<!doctype html><html><head><meta charset=\"utf-8\"><title>labelling runs</title><style>"
    "body{font-family:sans-serif;margin:1.5em;max-width:1200px}"
    "section.point{border-top:2px solid #999;margin-top:1.5em;padding-top:.5em}"
    ".pictures img,.pictures video{max-width:32%;margin:.5%;vertical-align:top}"
    "fieldset{display:inline-block;vertical-align:top;margin:.3em}"
    "textarea{width:40em;height:3em;vertical-align:top}.status{margin-left:1em}"
    "</style></head><body><h1>Labelling runs</h1><p>For each run: watch the movie, look at the "
    "path with the cell's contours along it and at the kymograph of the cortex activator, then "
    "choose the class of the motion and the shape of the cell (<i>unsure</i> when you cannot "
    "tell), write a note if you like, and save. A saved label goes into the sweep database with "
    "your name and the time; saving again adds a new label, and your latest one counts. The page "
    "saves only when opened through <code>amoeba labels serve</code>.</p>"
    "<p><label>Your name: <input id=\"labeller\" size=\"30\"></label></p>\n";

// Posts a section's choice to the server and shows its answer (the refusal's line as it is).
constexpr const char* kScript = R"(<script>
const labeller = document.getElementById('labeller');
labeller.value = localStorage.getItem('amoeba-labeller') || '';
labeller.addEventListener('input', () => localStorage.setItem('amoeba-labeller', labeller.value));
async function save(section) {
  const id = section.dataset.point;
  const picked = group => {
    const r = section.querySelector('input[name="' + group + '-' + id + '"]:checked');
    return r ? r.value : '';
  };
  const label = {point_id: id, class: picked('class'), shape: picked('shape'),
                 note: section.querySelector('textarea.note').value,
                 labeller: labeller.value.trim()};
  const status = section.querySelector('.status');
  status.textContent = 'saving';
  try {
    const r = await fetch('/labels', {method: 'POST', headers: {'Content-Type': 'application/json'},
                                      body: JSON.stringify(label)});
    const text = await r.text();
    if (r.ok) {
      const saved = JSON.parse(text);
      status.textContent = 'saved: ' + saved.class + ', ' + saved.shape +
                           ' (' + saved.labelled_at + ')';
      section.dataset.saved = saved.labelled_at;
    } else {
      status.textContent = 'not saved: ' + text;
    }
  } catch (e) {
    status.textContent = 'not saved: no server (open this page through amoeba labels serve)';
  }
}
for (const s of document.querySelectorAll('section.point'))
  s.querySelector('button.save').addEventListener('click', () => save(s));
</script>
)";

void choices(std::ofstream& out, const char* group, const std::string& id,
             const std::vector<std::string>& values) {
  out << "<fieldset class=\"" << group << "\"><legend>" << group << "</legend>";
  for (const std::string& v : values)
    out << "<label><input type=\"radio\" name=\"" << group << "-" << id << "\" value=\"" << v
        << "\">" << v << "</label><br>";
  out << "</fieldset>";
}

}  // namespace

int write_label_page(const ReportOptions& opt) {
  PageFolder folder(opt.out);
  Store store(opt.db, Database::Mode::ReadOnly);
  // In the order of the ids (hashes of the scenes), not of the sweep's enumeration, so that a
  // point's place on the page says nothing of its place in the diagram.
  const Table table =
      select_points(store.db(), {"point_id", "profile", "kC", "k_sigma"}, {{"state", "finished"}});
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : table.rows) {
    std::vector<std::string> r;
    for (const Value& v : row) r.push_back(value_text(v));
    rows.push_back(std::move(r));
  }
  std::sort(rows.begin(), rows.end());
  const fs::path runs = Store::runs_dir_for(opt.db);

  std::ofstream html(folder.path() / "index.html");
  html << kHead;
  std::vector<PointToDraw> to_draw;
  std::vector<const std::vector<std::string>*> shown_rows;
  for (const auto& r : rows) {
    const std::string& id = r[0];
    const fs::path run_h5 = runs / id / "run.h5";
    if (!fs::exists(run_h5)) {
      std::fprintf(stderr, "report: %s: no run file %s, not on the page\n", id.c_str(),
                   run_h5.c_str());
      continue;
    }
    to_draw.push_back({id, run_h5, folder.path() / "points" / id, folder.out() / "points" / id});
    shown_rows.push_back(&r);
  }
  const auto pictures = draw_points(to_draw, label_plot_kinds(), opt.movies, opt.python, opt.jobs);
  int shown = 0;
  for (std::size_t k = 0; k < to_draw.size(); ++k) {
    const auto& r = *shown_rows[k];
    const std::string& id = r[0];
    const std::string dir = "points/" + id;
    const PointPictures& drawn = pictures[k];
    const std::string e = html_escape(id);
    html << "<section class=\"point\" id=\"point-" << e << "\" data-point=\"" << e << "\"><h2>run "
         << e << "</h2>";
    if (opt.show_axes)
      html << "<p class=\"axes\">start " << html_escape(r[1]) << ", kC = " << html_escape(r[2])
           << ", k_sigma = " << html_escape(r[3]) << "</p>";
    html << "<div class=\"pictures\">";
    if (!drawn.movie.empty()) html << movie_html(dir + "/" + drawn.movie);
    for (const auto& [kind, f] : drawn.plots)
      html << "<a href=\"" << dir << "/" << f << "\"><img src=\"" << dir << "/" << f << "\" alt=\""
           << kind << "\"></a>";
    html << "</div><form onsubmit=\"return false\">";
    choices(html, "class", e, label_classes());
    choices(html, "shape", e, label_shapes());
    html << "<fieldset><legend>note</legend><textarea class=\"note\" maxlength=\"" << kMaxNoteBytes
         << "\">"
         << "</textarea></fieldset><br><button type=\"button\" class=\"save\">save</button>"
         << "<span class=\"status\"></span></form></section>\n";
    ++shown;
  }
  html << kScript << "</body></html>\n";
  html.close();
  folder.commit();
  std::fprintf(stderr, "wrote %s (%d points to label)\n", (folder.out() / "index.html").c_str(),
               shown);
  return kExitOk;
}

}  // namespace amoeba::sweep
