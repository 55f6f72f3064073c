#include "sweep/report/compare_page.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

namespace amoeba::sweep {

namespace {

// The page's script: the points named in the query, one column each; a name the sweep does
// not hold is said to be unknown.
constexpr const char* kCompareScript = R"(<script>
(() => {
  const wanted = (new URLSearchParams(location.search).get('points') || '')
      .split(',').filter(x => x);
  const out = document.getElementById('compared');
  if (!wanted.length) {
    out.textContent = 'No point chosen: tick points in the table of the report (index.html) ' +
                      'and follow its compare link.';
    return;
  }
  for (const id of wanted) {
    const p = Object.prototype.hasOwnProperty.call(POINTS, id) ? POINTS[id] : null;
    const column = document.createElement('div');
    column.className = 'column';
    column.dataset.point = id;
    const head = document.createElement('h2');
    head.textContent = p ? id : 'no point ' + id + ' in this sweep';
    column.appendChild(head);
    if (p) {
      const caption = document.createElement('p');
      caption.textContent = p.caption;
      column.appendChild(caption);
      for (const f of p.pictures) {
        const img = document.createElement('img');
        img.src = 'points/' + id + '/' + f;
        img.alt = f;
        column.appendChild(img);
      }
    }
    out.appendChild(column);
  }
})();
</script>)";

}  // namespace

const std::vector<std::string>& compared_plot_kinds() {
  static const std::vector<std::string> kinds{"trajectory", "kymograph", "timeline"};
  return kinds;
}

void write_compare_page(const std::filesystem::path& file,
                        const std::vector<ComparedPoint>& points) {
  nlohmann::json data = nlohmann::json::object();
  for (const auto& p : points) data[p.id] = {{"caption", p.caption}, {"pictures", p.pictures}};
  // Inside a script element "</script" would end it and "<!--" change how it is read: every
  // '<' (only ever inside a JSON string) written as its escape. Bytes that are not UTF-8 (a
  // damaged database) become U+FFFD rather than stop the report.
  std::string json;
  for (const char c : data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))
    json += c == '<' ? std::string("\\u003c") : std::string(1, c);
  std::ofstream html(file);
  html << "<!doctype html><html><head><meta charset=\"utf-8\"><title>compare points</title>"
       << "<style>body{font-family:sans-serif;margin:1.5em}#compared{display:flex;gap:1em;"
       << "align-items:flex-start}.column{flex:1;min-width:0}.column img{width:100%}</style>"
       << "</head><body><p><a href=\"index.html\">back to the sweep</a></p><h1>Points side by "
       << "side</h1><div id=\"compared\"></div><script>const POINTS = " << json << ";</script>"
       << kCompareScript << "</body></html>\n";
}

}  // namespace amoeba::sweep
