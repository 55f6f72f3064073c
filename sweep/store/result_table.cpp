#include "sweep/store/result_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "input/input_error.hpp"
#include "input/json_parse.hpp"
#include "scene/preset.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kTableFormat = "amoeba-result-table/1";
// Numbers of the analysis at its top level; the metrics are also read by bare name.
const std::vector<std::string> kTopNumbers = {"rd_period", "margin", "t_reached", "wall_seconds",
                                              "run_file_bytes"};
const std::vector<std::string> kBareMetrics = {
    "cortical_flow",    "cytosolic_flow", "mean_elongation", "mean_polarity", "mean_speed",
    "net_displacement", "path_length",    "straightness",    "turning_rate",  "vacf_first_zero"};

std::optional<double> finite(const json& v) {
  if (!v.is_number()) return std::nullopt;
  const double d = v.get<double>();
  return std::isfinite(d) ? std::optional<double>(d) : std::nullopt;
}

// A perturbation that changes the start: a mode or noise of any amplitude above zero.
bool is_perturbed(const json& scene) {
  if (!scene.contains("initial") || !scene["initial"].is_object()) return false;
  const json& q = scene["initial"].value("perturbation", json());
  if (!q.is_object()) return false;
  for (const char* key : {"amplitude", "noise"})
    if (q.contains(key) && q[key].is_number() && q[key].get<double>() != 0) return true;
  return false;
}

// What a table keeps of an analysis: its scalars, not the VACF and the rules.
json scalars_of(const json& analysis) {
  json out = json::object();
  for (const char* key : {"rd_period", "margin", "nearest_class"})
    if (analysis.contains(key) && !analysis[key].is_null()) out[key] = analysis[key];
  for (const char* group : {"metrics", "features"}) {
    json g = json::object();
    if (analysis.contains(group) && analysis[group].is_object())
      for (const auto& [k, v] : analysis[group].items())
        if (v.is_number() || v.is_string() || v.is_boolean()) g[k] = v;
    out[group] = g;
  }
  return out;
}

bool is_sqlite(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char head[16] = {};
  in.read(head, sizeof head);
  return in.gcount() == 16 && std::string(head, 16) == std::string("SQLite format 3\0", 16);
}

// One source's points, skipping scenes already seen.
void read_database(const fs::path& path, ResultTable& out, std::set<std::string>& seen) {
  Store store(path, Database::Mode::ReadOnly, "--db");
  std::string sweep_name;
  if (store.db().has("sweep")) {
    auto name = store.db().prepare("SELECT name FROM sweep WHERE id = 1");
    if (name.step()) sweep_name = name.text(0);
  }
  out.sweeps.push_back(sweep_name);
  if (out.sweeps.size() == 1)
    if (const auto o = store.orchestrator())
      out.session = {o->command, o->started_at, o->stopped_cleanly ? o->stopped_at : "",
                     o->workers};
  auto st = store.db().prepare(
      "SELECT point_id, state, profile, kC, k_sigma, scene_json, sim_status, motility_class, "
      "shape, rd_pattern, analysis_json, t_reached, preset, ended_by, engine_version, "
      "classifier_version, wall_seconds, run_dir, axes_json FROM points ORDER BY ordinal");
  while (st.step()) {
    const std::string id = st.text(0);
    // A run the model itself stopped is an outcome (class ill_posed), though the sweep keeps
    // the point as failed (nothing to analyse, never retried).
    const bool ill_posed = st.text(6) == kIllPosed;
    if (!ill_posed && (st.text(1) != "finished" || st.is_null(7))) {
      ++out.unfinished;
      continue;
    }
    if (!seen.insert(id).second) {
      ++out.duplicates;
      continue;
    }
    ResultPoint p;
    p.point_id = id;
    p.sweep = sweep_name;
    p.profile = st.text(2);
    p.kC = st.real(3).value_or(0);
    p.k_sigma = st.real(4).value_or(0);
    // The grid as the engine resolves it: a preset fills domain.N from eps / h.
    json scene = json::parse(st.text(5), nullptr, false);
    if (scene.is_object()) {
      try {
        scene = apply_preset(scene);
      } catch (const InputError&) {  // a scene the plan accepted: not expected; keep it as is
      }
    }
    if (scene.is_object() && scene.contains("domain") && scene["domain"].is_object()) {
      p.L = scene["domain"].value("L", 0.0);
      p.N = scene["domain"].value("N", 0);
    }
    p.perturbed = scene.is_object() && is_perturbed(scene);
    p.motility_class = ill_posed && st.is_null(7) ? std::string("ill_posed") : st.text(7);
    p.shape = st.text(8);
    p.rd_pattern = st.text(9);
    const json analysis =
        st.is_null(10) ? json::object() : json::parse(st.text(10), nullptr, false);
    p.analysis = analysis.is_object() ? scalars_of(analysis) : json::object();
    if (!st.is_null(11)) p.analysis["t_reached"] = *st.real(11);
    if (!st.is_null(16)) p.analysis["wall_seconds"] = *st.real(16);
    // What the run costs on disk (the run file; the checkpoint is scratch): a point whose
    // runs folder is gone has none.
    std::error_code ec;
    const auto bytes = fs::file_size(fs::path(st.text(17)) / "run.h5", ec);
    if (!ec) p.analysis["run_file_bytes"] = static_cast<double>(bytes);
    p.preset = st.text(12);
    p.ended_by = st.text(13);
    p.engine_version = st.text(14);
    p.classifier_version = st.text(15);
    p.parameters = parameter_set(json::parse(st.text(18), nullptr, false));
    out.points.push_back(std::move(p));
  }
}

void read_table_file(const fs::path& path, ResultTable& out, std::set<std::string>& seen) {
  const std::string where = path.string();
  json doc;
  try {
    doc = parse_json_file(path);
  } catch (const JsonError& e) {
    throw InputError(where + ": " + e.what());
  }
  if (!doc.is_object() || doc.value("format", std::string()) != kTableFormat)
    throw InputError(where + ": neither a sweep database nor a result table (format " +
                     kTableFormat + ")");
  const json& pts = doc.value("points", json());
  if (!pts.is_array()) throw InputError(where + ".points: must be a list");
  out.sweeps.push_back(doc.value("sweep", std::string()));
  const json& session = doc.value("session", json::object());
  if (out.sweeps.size() == 1 && session.is_object())
    out.session = {session.value("command", ""), session.value("started_at", ""),
                   session.value("stopped_at", ""), session.value("workers", 0)};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const json& r = pts[i];
    const std::string at = where + ".points[" + std::to_string(i) + "]";
    const auto text = [&](const char* key) {
      const json& v = r.is_object() ? r.value(key, json("")) : json();
      if (!v.is_string()) throw InputError(at + "." + key + ": must be a string");
      return v.get<std::string>();
    };
    const auto number = [&](const char* key) {
      const json& v = r.is_object() ? r.value(key, json(0.0)) : json();
      if (!v.is_number()) throw InputError(at + "." + key + ": must be a number");
      return v.get<double>();
    };
    ResultPoint p;
    p.point_id = text("point_id");
    if (p.point_id.empty()) throw InputError(at + ".point_id: is missing");
    if (!seen.insert(p.point_id).second) {
      ++out.duplicates;
      continue;
    }
    p.sweep = out.sweeps.back();
    p.profile = text("profile");
    p.preset = text("preset");
    p.kC = number("kC");
    p.k_sigma = number("k_sigma");
    p.L = number("L");
    p.N = static_cast<int>(number("N"));
    p.perturbed = r.value("perturbed", false);
    p.motility_class = text("class");
    p.shape = text("shape");
    p.rd_pattern = text("rd_pattern");
    p.ended_by = text("ended_by");
    p.engine_version = text("engine_version");
    p.classifier_version = text("classifier_version");
    const json& a = r.value("analysis", json::object());
    if (!a.is_object()) throw InputError(at + ".analysis: must be an object");
    p.analysis = a;
    const json& set = r.value("parameters", json::object());
    if (!set.is_object()) throw InputError(at + ".parameters: must be an object");
    p.parameters = set;
    out.points.push_back(std::move(p));
  }
}

}  // namespace

std::optional<double> ResultPoint::number(const std::string& name) const {
  if (name == "kC") return kC;
  if (name == "k_sigma") return k_sigma;
  if (name == "L") return L;
  for (const char* group : {"metrics", "features"}) {
    const std::string prefix = std::string(group) + ".";
    if (name.rfind(prefix, 0) == 0) {
      const json& g = analysis.value(group, json::object());
      return g.is_object() ? finite(g.value(name.substr(prefix.size()), json())) : std::nullopt;
    }
  }
  if (std::find(kTopNumbers.begin(), kTopNumbers.end(), name) != kTopNumbers.end())
    return finite(analysis.value(name, json()));
  const json& metrics = analysis.value("metrics", json::object());
  return metrics.is_object() ? finite(metrics.value(name, json())) : std::nullopt;
}

const std::string& ResultPoint::label(const std::string& name) const {
  if (name == "class") return motility_class;
  if (name == "shape") return shape;
  if (name == "rd_pattern") return rd_pattern;
  if (name == "profile") return profile;
  if (name == "sweep") return sweep;
  if (name == "preset") return preset;
  throw InputError("no label " + name);
}

const std::vector<std::string>& result_label_fields() {
  static const std::vector<std::string> fields = {"class",   "shape", "rd_pattern",
                                                  "profile", "sweep", "preset"};
  return fields;
}

bool is_result_number(const std::string& name) {
  if (name.rfind("metrics.", 0) == 0) return name.size() > 8;
  if (name.rfind("features.", 0) == 0) return name.size() > 9;
  for (const auto* list : {&kTopNumbers, &kBareMetrics})
    if (std::find(list->begin(), list->end(), name) != list->end()) return true;
  return name == "kC" || name == "k_sigma" || name == "L";
}

ResultTable load_result_table(const std::vector<fs::path>& sources) {
  ResultTable out;
  std::set<std::string> seen;
  for (const auto& path : sources) {
    if (!fs::exists(path)) throw InputError(path.string() + ": no such file");
    if (is_sqlite(path))
      read_database(path, out, seen);
    else
      read_table_file(path, out, seen);
  }
  return out;
}

void write_result_table(std::ostream& out, const ResultTable& table, const std::string& sweep) {
  json pts = json::array();
  for (const auto& p : table.points) {
    pts.push_back({{"point_id", p.point_id},
                   {"profile", p.profile},
                   {"kC", p.kC},
                   {"k_sigma", p.k_sigma},
                   {"L", p.L},
                   {"N", p.N},
                   {"preset", p.preset},
                   {"perturbed", p.perturbed},
                   {"class", p.motility_class},
                   {"shape", p.shape},
                   {"rd_pattern", p.rd_pattern},
                   {"ended_by", p.ended_by},
                   {"engine_version", p.engine_version},
                   {"classifier_version", p.classifier_version},
                   {"analysis", p.analysis}});
    if (!p.parameters.empty()) pts.back()["parameters"] = p.parameters;
  }
  // One point a line: a re-export after new points shows as added lines in a diff.
  out << "{\"format\": \"" << kTableFormat << "\", \"sweep\": " << json(sweep).dump()
      << ", \"unfinished\": " << table.unfinished << ",\n \"session\": "
      << json{{"command", table.session.command},
              {"started_at", table.session.started_at},
              {"stopped_at", table.session.stopped_at},
              {"workers", table.session.workers}}
             .dump()
      << ",\n \"points\": [\n";
  for (std::size_t i = 0; i < pts.size(); ++i)
    out << "  " << pts[i].dump() << (i + 1 < pts.size() ? ",\n" : "\n");
  out << " ]}\n";
}

}  // namespace amoeba::sweep
