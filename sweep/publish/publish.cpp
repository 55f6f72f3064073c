#include "sweep/publish/publish.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "input/atomic_file.hpp"
#include "input/input_error.hpp"
#include "sweep/publish/generators.hpp"

namespace amoeba::sweep {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kOpen = "<!-- publish: ";
constexpr std::string_view kOpenEnd = " -->";
constexpr std::string_view kClose = "<!-- end publish -->";

GeneratorArgs parse_args(std::istringstream& words) {
  GeneratorArgs a;
  for (std::string w; words >> w;) {
    const auto eq = w.find('=');
    if (eq == std::string::npos)
      a.tables.push_back(w);
    else if (!a.options.emplace(w.substr(0, eq), w.substr(eq + 1)).second)
      throw InputError("option '" + w.substr(0, eq) + "' given twice");
  }
  return a;
}

}  // namespace

std::vector<fs::path> published_documents(const fs::path& root) {
  std::vector<fs::path> docs;
  if (fs::exists(root / "README.md")) docs.push_back("README.md");
  if (fs::is_directory(root / "results")) {
    std::vector<fs::path> results;
    for (const auto& e : fs::directory_iterator(root / "results"))
      if (e.is_regular_file() && e.path().extension() == ".md")
        results.push_back(fs::path("results") / e.path().filename());
    std::sort(results.begin(), results.end());
    docs.insert(docs.end(), results.begin(), results.end());
  }
  return docs;
}

std::vector<PublishedPart> publish(const fs::path& root, const std::vector<fs::path>& documents,
                                   bool check) {
  PublishData data(root);
  std::vector<PublishedPart> parts;
  for (const auto& doc : documents) {
    std::ifstream in(root / doc);
    if (!in) throw InputError(doc.string() + ": cannot be read");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    std::string out;
    bool changed = false;
    std::size_t at = 0;
    for (;;) {
      auto open = text.find(kOpen, at);
      // A marker quoted in inline code (`<!-- publish: ...`) is documentation, not a part.
      while (open != std::string::npos && open > 0 && text[open - 1] == '`')
        open = text.find(kOpen, open + kOpen.size());
      if (open == std::string::npos) break;
      PublishedPart part;
      part.document = doc;
      part.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + open, '\n'));
      const std::string where = doc.string() + ":" + std::to_string(part.line);
      const auto open_end = text.find(kOpenEnd, open + kOpen.size());
      const auto close = text.find(kClose, open);
      if (open_end == std::string::npos || close == std::string::npos || close < open_end)
        throw InputError(where + ": a publish marker without its " + std::string(kClose));
      part.directive = text.substr(open + kOpen.size(), open_end - open - kOpen.size());
      std::istringstream words(part.directive);
      std::string name;
      words >> name;
      const Generator* g = find_generator(name);
      if (!g) throw InputError(where + ": no generator '" + name + "'");
      std::string made;
      try {
        made = g->make(parse_args(words), data);
      } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
      }
      if (!g->inline_text) made = "\n" + made;  // a block starts on the line after the marker
      const auto body = open_end + kOpenEnd.size();
      part.changed = text.compare(body, close - body, made) != 0;
      changed = changed || part.changed;
      out.append(text, at, body - at);
      out += made;
      at = close;
      parts.push_back(std::move(part));
    }
    out.append(text, at, std::string::npos);
    if (changed && !check) write_atomically(root / doc, out, false);
  }
  return parts;
}

}  // namespace amoeba::sweep
