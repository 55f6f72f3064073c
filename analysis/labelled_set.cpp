#include "analysis/labelled_set.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "analysis/classifier_series.hpp"
#include "analysis/classify.hpp"
#include "input/input_error.hpp"
#include "input/json_parse.hpp"
#include "io/h5.hpp"

namespace amoeba::analysis {

int LabelledCheck::agree() const {
  return static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const LabelledRun& r) {
    return r.predicted == r.label;
  }));
}

std::string LabelledCheck::markdown() const {
  std::vector<std::string> columns = motility_classes();
  columns.push_back(kUndetermined);
  std::map<std::pair<std::string, std::string>, int> n;
  for (const auto& r : runs) ++n[{r.label, r.predicted}];
  std::ostringstream md;
  md << "Agreement: " << agree() << " of " << runs.size() << " runs.\n\n| label \\ classifier |";
  for (const auto& c : columns) md << " " << c << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& row : motility_classes()) {
    md << "| " << row << " |";
    for (const auto& c : columns) {
      const auto it = n.find({row, c});
      md << " " << (it == n.end() ? 0 : it->second) << " |";
    }
    md << "\n";
  }
  bool header = false;
  for (const auto& r : runs) {
    if (r.predicted == r.label) continue;
    if (!header) md << "\nDisagreements:\n\n";
    header = true;
    char margin[32];
    std::snprintf(margin, sizeof margin, "%.3f", r.margin);
    md << "- " << r.series << ": labelled " << r.label << ", classified " << r.predicted
       << (r.predicted == kUndetermined ? " (nearest " + r.nearest + ")" : "") << ", margin "
       << margin << ". Label reason: " << r.reason << "\n";
  }
  return md.str();
}

LabelledCheck check_labelled_set(const std::string& dir, const Thresholds& th) {
  namespace fs = std::filesystem;
  const fs::path manifest = fs::path(dir) / "labels.json";
  nlohmann::json j;
  try {
    j = parse_json_file(manifest.string());
  } catch (const JsonError& e) {
    throw InputError(manifest.string() + ": " + e.what());
  }
  if (!j.is_object() || !j.contains("runs") || !j["runs"].is_array())
    throw InputError(manifest.string() + ": runs: must be an array");
  const auto& classes = motility_classes();
  LabelledCheck out;
  for (std::size_t i = 0; i < j["runs"].size(); ++i) {
    const auto& e = j["runs"][i];
    const std::string where = manifest.string() + ": runs[" + std::to_string(i) + "]";
    for (const char* key : {"series", "label", "reason"})
      if (!e.is_object() || !e.contains(key) || !e[key].is_string() ||
          e[key].get<std::string>().empty())
        throw InputError(where + "." + key + ": must be a non-empty string");
    LabelledRun r;
    r.series = e["series"];
    r.label = e["label"];
    r.reason = e["reason"];
    if (std::find(classes.begin(), classes.end(), r.label) == classes.end())
      throw InputError(where + ".label: must be one of the five motility classes, got " +
                       r.label);
    ClassifierSeries s;
    try {
      s = read_classifier_series((fs::path(dir) / r.series).string());
    } catch (const InputError& err) {
      throw InputError(where + ".series: " + r.series + ": " + err.what());
    } catch (const h5::Error& err) {
      throw InputError(where + ".series: " + r.series + ": " + err.what());
    }
    r.duration = s.t.back() - s.t.front();
    const Classification c = classify(series_features(s, th).motility, th);
    r.predicted = c.motility_class;
    r.nearest = c.nearest_class;
    r.margin = c.margin;
    out.runs.push_back(std::move(r));
  }
  return out;
}

}  // namespace amoeba::analysis
