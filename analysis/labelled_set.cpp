#include "analysis/labelled_set.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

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
  return static_cast<int>(std::count_if(
      rs.begin(), rs.end(), [](const LabelledRun* r) { return r->predicted == r->label; }));
}

namespace {

// Cohen's kappa of (label, prediction) pairs; 0 for none.
double cohen_kappa(const std::vector<std::pair<std::string, std::string>>& pairs) {
  if (pairs.empty()) return 0;
  const double n = static_cast<double>(pairs.size());
  std::map<std::string, double> by_label, by_classifier;
  double observed = 0;
  for (const auto& [label, predicted] : pairs) {
    by_label[label] += 1 / n;
    by_classifier[predicted] += 1 / n;
    observed += (label == predicted) / n;
  }
  double chance = 0;
  for (const auto& [c, p] : by_label)
    if (by_classifier.count(c)) chance += p * by_classifier[c];
  return chance < 1 ? (observed - chance) / (1 - chance) : 1.0;
}

// A confusion table in Markdown: rows the labels, columns the predictions.
void confusion(std::ostringstream& md, const std::string& corner,
               const std::vector<std::string>& rows, const std::vector<std::string>& columns,
               const std::map<std::pair<std::string, std::string>, int>& n) {
  md << "| " << corner << " |";
  for (const auto& c : columns) md << " " << c << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& row : rows) {
    md << "| " << row << " |";
    for (const auto& c : columns) {
      const auto it = n.find({row, c});
      md << " " << (it == n.end() ? 0 : it->second) << " |";
    }
    md << "\n";
  }
}

}  // namespace

double LabelledCheck::kappa(const std::string& set) const {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto* r : in(set)) pairs.emplace_back(r->label, r->predicted);
  return cohen_kappa(pairs);
}

std::vector<const LabelledRun*> LabelledCheck::shapes_in(const std::string& set) const {
  std::vector<const LabelledRun*> out;
  for (const auto* r : in(set))
    if (r->shape_compared()) out.push_back(r);
  return out;
}

int LabelledCheck::shape_agree(const std::string& set) const {
  const auto rs = shapes_in(set);
  return static_cast<int>(std::count_if(rs.begin(), rs.end(), [](const LabelledRun* r) {
    return r->shape_predicted == r->shape_label;
  }));
}

double LabelledCheck::shape_kappa(const std::string& set) const {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const auto* r : shapes_in(set)) pairs.emplace_back(r->shape_label, r->shape_predicted);
  return cohen_kappa(pairs);
}

std::string LabelledCheck::markdown() const {
  std::vector<std::string> columns = motility_classes();
  columns.push_back(kUndetermined);
  std::ostringstream md;
  md << "Split: " << split_rule << "\n";
  for (const std::string set : {kHeldOutSet, kSeenSet, kTuningSet}) {
    const auto rs = in(set);
    if (set == kSeenSet && rs.empty()) continue;  // nothing was ever held out and then seen
    md << "\n### "
       << (set == kHeldOutSet ? "Held-out set"
           : set == kSeenSet
               ? "Held out, then in view when a later version was chosen (seen_by; in-sample)"
               : "Tuning set (in-sample)")
       << "\n\n";
    if (rs.empty()) {
      md << "No runs.\n";
      continue;
    }
    std::map<std::pair<std::string, std::string>, int> n;
    for (const auto* r : rs) ++n[{r->label, r->predicted}];
    char kappa_text[32];
    std::snprintf(kappa_text, sizeof kappa_text, "%.3f", kappa(set));
    md << "Agreement: " << agree(set) << " of " << rs.size() << " runs; Cohen's kappa "
       << kappa_text << ".\n\n";
    confusion(md, "label \\ classifier", motility_classes(), columns, n);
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
    const auto shaped = shapes_in(set);
    md << "\nShapes: ";
    if (shaped.empty()) {
      md << "no run of this set has both a labelled shape and a series with shape "
            "descriptors.\n";
      continue;
    }
    std::map<std::pair<std::string, std::string>, int> m;
    std::vector<std::string> rows;
    for (const auto* r : shaped) ++m[{r->shape_label, r->shape_predicted}];
    for (const auto& label : kShapeLabels)
      for (const auto* r : shaped)
        if (r->shape_label == label || r->shape_predicted == label) {
          rows.push_back(label);
          break;
        }
    std::snprintf(kappa_text, sizeof kappa_text, "%.3f", shape_kappa(set));
    md << shape_agree(set) << " of " << shaped.size() << " runs with a labelled shape agree ("
       << rs.size() - shaped.size() << " without one or without descriptors); Cohen's kappa "
       << kappa_text << ".\n\n";
    confusion(md, "label \\ shape rules", rows, rows, m);
  }
  return md.str();
}

std::string LabelledCheck::readings_markdown() const {
  std::map<std::string, std::array<int, 3>> groups;  // runs, footprint, literal
  for (const auto& r : runs) {
    const std::string group = r.set == kTuningSet ? "tuning set"
                              : r.seen_by.empty() ? "held out"
                                                  : "held out, seen by version " + r.seen_by;
    auto& g = groups[group];
    ++g[0];
    const bool current = r.predicted == r.label, other = r.predicted_other_reading == r.label;
    g[1] += literal_reading ? other : current;
    g[2] += literal_reading ? current : other;
  }
  std::ostringstream md;
  md << "| runs | n | footprint reading agrees | literal reading agrees |\n|---|---|---|---|\n";
  for (const auto& [group, g] : groups)
    md << "| " << group << " | " << g[0] << " | " << g[1] << " | " << g[2] << " |\n";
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
  out.literal_reading = th.stationary_literal;
  if (!j.contains("split") || !j["split"].is_object() || !j["split"].contains("rule") ||
      !j["split"]["rule"].is_string() || j["split"]["rule"].get<std::string>().empty())
    throw InputError(manifest.string() +
                     ": split.rule: must say how the runs were split into "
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
    if (e.contains("seen_by")) {
      const std::string v = e["seen_by"].is_string() ? e["seen_by"].get<std::string>() : "";
      // 1 to 6 digits, no leading zero: a version number std::stoi reads without overflow
      if (v.empty() || v.size() > 6 || v.find_first_not_of("0123456789") != std::string::npos ||
          v[0] == '0')
        throw InputError(where + ".seen_by: must be a classifier version (\"1\", \"2\", ...)");
      if (r.set != kHeldOutSet)
        throw InputError(where + ".seen_by: only a held-out run can be seen by a later version");
      r.seen_by = v;
      const int current = std::stoi(kClassifierVersion);
      if (std::stoi(r.seen_by) > current)
        throw InputError(where + ".seen_by: version " + r.seen_by +
                         " is later than this classifier's (" + kClassifierVersion + ")");
      r.set = kSeenSet;  // its label shaped this version (or an earlier one it inherits from)
    }
    if (std::find(classes.begin(), classes.end(), r.label) == classes.end())
      throw InputError(where + ".label: must be one of the five motility classes, got " + r.label);
    ClassifierSeries s;
    try {
      s = read_classifier_series((fs::path(dir) / r.series).string());
    } catch (const InputError& err) {
      throw InputError(where + ".series: " + r.series + ": " + err.what());
    } catch (const h5::Error& err) {
      throw InputError(where + ".series: " + r.series + ": " + err.what());
    }
    r.duration = s.t.back() - s.t.front();
    if (e.contains("shape")) {
      if (!e["shape"].is_string())
        throw InputError(where + ".shape: must be a shape name or unsure");
      const std::string shape = e["shape"];
      if (shape != "unsure") {
        if (std::find(kShapeLabels.begin(), kShapeLabels.end(), shape) == kShapeLabels.end())
          throw InputError(where + ".shape: must be one of the seven shapes or unsure, got " +
                           shape);
        r.shape_label = shape;
      }
    }
    if (!s.shape.empty()) r.shape_predicted = run_shape(s.shape, th);
    const MotilityFeatures f = series_features(s, th).motility;
    const Classification c = classify(f, th);
    Thresholds other = th;
    other.stationary_literal = !th.stationary_literal;
    r.predicted_other_reading = classify(f, other).motility_class;
    r.predicted = c.motility_class;
    r.nearest = c.nearest_class;
    r.margin = c.margin;
    out.runs.push_back(std::move(r));
  }
  return out;
}

}  // namespace amoeba::analysis
