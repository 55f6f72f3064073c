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

std::vector<const LabelledRun*> LabelledCheck::in(const std::string& set) const {
  std::vector<const LabelledRun*> out;
  for (const auto& r : runs)
    if (r.set == set) out.push_back(&r);
  return out;
}

int LabelledCheck::agree(const std::string& set) const {
  const auto rs = in(set);
  return static_cast<int>(
      std::count_if(rs.begin(), rs.end(), [](const LabelledRun* r) { return r->predicted == r->label; }));
}

double LabelledCheck::kappa(const std::string& set) const {
  const auto rs = in(set);
  if (rs.empty()) return 0;
  const double n = static_cast<double>(rs.size());
  std::map<std::string, double> by_label, by_classifier;
  for (const auto* r : rs) by_label[r->label] += 1 / n, by_classifier[r->predicted] += 1 / n;
  double chance = 0;
  for (const auto& [c, p] : by_label)
    if (by_classifier.count(c)) chance += p * by_classifier[c];
  const double observed = agree(set) / n;
  return chance < 1 ? (observed - chance) / (1 - chance) : 1.0;
}

std::string LabelledCheck::markdown() const {
  std::vector<std::string> columns = motility_classes();
  columns.push_back(kUndetermined);
  std::ostringstream md;
  md << "Split: " << split_rule << "\n";
  for (const std::string set : {kHeldOutSet, kTuningSet}) {
    const auto rs = in(set);
    md << "\n### " << (set == kHeldOutSet ? "Held-out set" : "Tuning set (in-sample)") << "\n\n";
    if (rs.empty()) {
      md << "No runs.\n";
      continue;
    }
    std::map<std::pair<std::string, std::string>, int> n;
    for (const auto* r : rs) ++n[{r->label, r->predicted}];
    char kappa_text[32];
    std::snprintf(kappa_text, sizeof kappa_text, "%.3f", kappa(set));
    md << "Agreement: " << agree(set) << " of " << rs.size() << " runs; Cohen's kappa "
       << kappa_text << ".\n\n| label \\ classifier |";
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
    for (const auto* r : rs) {
      if (r->predicted == r->label) continue;
      if (!header) md << "\nDisagreements:\n\n";
      header = true;
      char margin[32];
      std::snprintf(margin, sizeof margin, "%.3f", r->margin);
      md << "- " << r->series << ": labelled " << r->label << ", classified " << r->predicted
         << (r->predicted == kUndetermined ? " (nearest " + r->nearest + ")" : "") << ", margin "
         << margin << ". Label reason: " << r->reason << "\n";
    }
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
  if (!j.contains("split") || !j["split"].is_object() || !j["split"].contains("rule") ||
      !j["split"]["rule"].is_string() || j["split"]["rule"].get<std::string>().empty())
    throw InputError(manifest.string() + ": split.rule: must say how the runs were split into "
                     "the tuning and the held-out set");
  out.split_rule = j["split"]["rule"];
  for (std::size_t i = 0; i < j["runs"].size(); ++i) {
    const auto& e = j["runs"][i];
    const std::string where = manifest.string() + ": runs[" + std::to_string(i) + "]";
    for (const char* key : {"series", "label", "reason", "set"})
      if (!e.is_object() || !e.contains(key) || !e[key].is_string() ||
          e[key].get<std::string>().empty())
        throw InputError(where + "." + key + ": must be a non-empty string");
    LabelledRun r;
    r.series = e["series"];
    r.label = e["label"];
    r.reason = e["reason"];
    r.set = e["set"];
    if (r.set != kTuningSet && r.set != kHeldOutSet)
      throw InputError(where + ".set: must be " + kTuningSet + " or " + kHeldOutSet + ", got " +
                       r.set);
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
