#include "sweep/labels/labels.hpp"

#include <algorithm>
#include <map>

#include "analysis/classify.hpp"
#include "analysis/shape.hpp"
#include "input/input_error.hpp"

namespace amoeba::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::vector<std::string> with_unsure(std::vector<std::string> choices) {
  choices.push_back(kUnsure);
  return choices;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// A string field of the request: absent is empty, anything but a string is refused.
std::string text_field(const json& body, const char* key) {
  if (!body.contains(key)) return "";
  if (!body[key].is_string()) throw InputError(std::string(key) + ": must be a string");
  return body[key].get<std::string>();
}

void check_choice(const char* key, const std::string& value,
                  const std::vector<std::string>& choices) {
  if (std::find(choices.begin(), choices.end(), value) == choices.end())
    throw InputError(std::string(key) + ": must be one of " + joined(choices) +
                     (value.empty() ? " (missing)" : ", got '" + value + "'"));
}

bool has_control_character(const std::string& s, bool allow_newlines) {
  return std::any_of(s.begin(), s.end(), [&](char c) {
    const auto u = static_cast<unsigned char>(c);
    if (allow_newlines && (c == '\n' || c == '\t')) return false;
    return u < 0x20 || u == 0x7f;
  });
}

}  // namespace

const std::vector<std::string>& label_classes() {
  static const auto classes = with_unsure(analysis::motility_classes());
  return classes;
}

const std::vector<std::string>& label_shapes() {
  static const auto shapes = with_unsure(analysis::kShapeLabels);
  return shapes;
}

Label label_from_json(const json& body) {
  if (!body.is_object()) throw InputError("body: must be a JSON object");
  for (const auto& [key, value] : body.items())
    if (key != "point_id" && key != "class" && key != "shape" && key != "note" && key != "labeller")
      throw InputError(key + ": unknown field (point_id, class, shape, note, labeller)");
  Label l;
  l.point_id = text_field(body, "point_id");
  l.motility_class = text_field(body, "class");
  l.shape = text_field(body, "shape");
  l.note = text_field(body, "note");
  l.labeller = text_field(body, "labeller");
  if (l.point_id.empty()) throw InputError("point_id: required");
  check_choice("class", l.motility_class, label_classes());
  check_choice("shape", l.shape, label_shapes());
  if (l.note.size() > kMaxNoteBytes)
    throw InputError("note: at most " + std::to_string(kMaxNoteBytes) + " bytes, got " +
                     std::to_string(l.note.size()));
  if (has_control_character(l.note, true))
    throw InputError("note: no control characters but newline and tab");
  // Who gave the label is what makes a labelled set citable: never anonymous.
  if (l.labeller.find_first_not_of(" \t") == std::string::npos)
    throw InputError("labeller: required, the name of who gives the label");
  if (l.labeller.size() > kMaxLabellerBytes)
    throw InputError("labeller: at most " + std::to_string(kMaxLabellerBytes) + " bytes");
  if (has_control_character(l.labeller, false)) throw InputError("labeller: no control characters");
  return l;
}

Label add_label(Store& store, Label label) {
  Database& db = store.db();
  db.transaction([&] {
    auto q = db.prepare("SELECT state FROM points WHERE point_id = ?1");
    q.bind(1, label.point_id);
    if (!q.step() || q.text(0) != "finished")
      throw InputError("point_id: no finished point '" + label.point_id + "' in this database");
    label.labelled_at = utc_now();
    db.prepare(
          "INSERT INTO labels (point_id, class, shape, note, labeller, labelled_at) "
          "VALUES (?1, ?2, ?3, ?4, ?5, ?6)")
        .bind_all(label.point_id, label.motility_class, label.shape, label.note, label.labeller,
                  label.labelled_at)
        .run();
  });
  return label;
}

std::vector<Label> read_labels(Store& store) {
  std::vector<Label> out;
  if (!store.db().has("labels")) return out;
  auto q = store.db().prepare(
      "SELECT point_id, class, shape, note, labeller, labelled_at FROM labels ORDER BY label_id");
  while (q.step())
    out.push_back({q.text(0), q.text(1), q.text(2), q.text(3), q.text(4), q.text(5)});
  return out;
}

json export_labels(Store& store, const fs::path& db) {
  std::map<std::string, std::vector<Label>> by_point;
  for (Label& l : read_labels(store)) by_point[l.point_id].push_back(std::move(l));
  const fs::path runs = fs::absolute(Store::runs_dir_for(db)).lexically_normal();
  json runs_out = json::array();
  for (const auto& [id, labels] : by_point) {
    auto q = store.db().prepare(
        "SELECT profile, kC, k_sigma, axes_json FROM points WHERE point_id = ?1");
    q.bind(1, id);
    if (!q.step()) continue;  // the table's reference keeps this from happening
    json run = {{"profile", q.is_null(0) ? json() : json(q.text(0))},
                {"kC", q.real(1) ? json(*q.real(1)) : json()},
                {"k_sigma", q.real(2) ? json(*q.real(2)) : json()},
                {"axes", json::parse(q.text(3))}};
    json all = json::array();
    std::map<std::string, json> latest;  // per labeller: rows come oldest first
    for (const Label& l : labels) {
      json row = {{"class", l.motility_class},
                  {"shape", l.shape},
                  {"note", l.note},
                  {"labeller", l.labeller},
                  {"labelled_at", l.labelled_at}};
      all.push_back(row);
      latest[l.labeller] = row;
    }
    json current = json::array();
    for (const auto& [who, row] : latest) current.push_back(row);
    json entry = {{"point_id", id},
                  {"run_file", (runs / id / "run.h5").string()},
                  {"run", run},
                  {"labels", all},
                  {"current", current}};
    // The fields of tests/analysis/labelled/labels.json where the current labels agree.
    const std::string first_class = current[0]["class"], first_shape = current[0]["shape"];
    const bool one_class = std::all_of(current.begin(), current.end(),
                                       [&](const json& r) { return r["class"] == first_class; });
    const bool one_shape = std::all_of(current.begin(), current.end(),
                                       [&](const json& r) { return r["shape"] == first_shape; });
    if (one_class && first_class != kUnsure) {
      entry["label"] = first_class;
      std::string reason;
      for (const auto& r : current)
        if (!r["note"].get<std::string>().empty())
          reason += (reason.empty() ? "" : " | ") + r["labeller"].get<std::string>() + ": " +
                    r["note"].get<std::string>();
      entry["reason"] = reason;
    }
    if (one_shape && first_shape != kUnsure) entry["shape"] = first_shape;
    runs_out.push_back(entry);
  }
  return {{"about",
           "Labels given to finished points of a sweep database by looking at their "
           "movie, trajectory with contours and kymograph (amoeba labels serve), with "
           "no classifier output shown. Format: schemas/labels.md."},
          {"format", "amoeba-labels/1"},
          {"database", fs::absolute(db).lexically_normal().string()},
          {"exported_at", utc_now()},
          {"runs", runs_out}};
}

}  // namespace amoeba::sweep
