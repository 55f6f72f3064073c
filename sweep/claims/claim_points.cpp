#include "sweep/claims/claim_points.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "analysis/classify.hpp"
#include "analysis/shape.hpp"
#include "input/input_error.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Numbers of the analysis stored at its top level; the metrics are also read by bare name.
const std::vector<std::string> kTopNumbers = {"rd_period", "margin"};
const std::vector<std::string> kAxisNumbers = {"kC", "k_sigma", "L", "t_reached"};

std::optional<double> finite(const json& v) {
  if (!v.is_number()) return std::nullopt;
  const double d = v.get<double>();
  return std::isfinite(d) ? std::optional<double>(d) : std::nullopt;
}

// A perturbation that changes the start: a mode or noise of any amplitude above zero.
bool is_perturbed(const json& scene) {
  const json* p = scene.contains("initial") ? &scene["initial"] : nullptr;
  if (!p || !p->contains("perturbation")) return false;
  const json& q = (*p)["perturbation"];
  if (!q.is_object()) return false;
  for (const char* key : {"amplitude", "noise"})
    if (q.contains(key) && q[key].is_number() && q[key].get<double>() != 0) return true;
  return false;
}

}  // namespace

std::optional<double> ClaimPoint::number(const std::string& name) const {
  if (name == "kC") return kC;
  if (name == "k_sigma") return k_sigma;
  if (name == "L") return L;
  if (!analysis.is_object()) return std::nullopt;
  if (name == "t_reached") return finite(analysis.value("t_reached", json()));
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

const std::string& ClaimPoint::label(const std::string& name) const {
  if (name == "class") return motility_class;
  if (name == "shape") return shape;
  if (name == "rd_pattern") return rd_pattern;
  if (name == "profile") return profile;
  if (name == "sweep") return sweep;
  throw InputError("no label " + name);
}

const std::vector<std::string>& claim_label_fields() {
  static const std::vector<std::string> fields = {"class", "shape", "rd_pattern", "profile",
                                                  "sweep"};
  return fields;
}

const std::vector<std::string>& claim_label_values(const std::string& field) {
  static const std::vector<std::string> classes = [] {
    auto c = analysis::motility_classes();
    c.insert(c.end(), {analysis::kUndetermined, "ill_posed"});
    return c;
  }();
  static const std::vector<std::string> patterns = {"rotation", "oscillation", "polarisation",
                                                    "none"};
  static const std::vector<std::string> any;
  if (field == "class") return classes;
  if (field == "shape") return analysis::kShapeLabels;
  if (field == "rd_pattern") return patterns;
  return any;
}

bool is_claim_number(const std::string& name) {
  static const std::set<std::string> bare = {
      "cortical_flow",  "cytosolic_flow", "mean_elongation", "mean_polarity",   "mean_speed",
      "net_displacement", "path_length",  "straightness",    "turning_rate",    "vacf_first_zero"};
  if (name.rfind("metrics.", 0) == 0 || name.rfind("features.", 0) == 0) return name.size() > 9;
  return bare.count(name) ||
         std::find(kTopNumbers.begin(), kTopNumbers.end(), name) != kTopNumbers.end() ||
         std::find(kAxisNumbers.begin(), kAxisNumbers.end(), name) != kAxisNumbers.end();
}

ClaimData load_claim_points(const std::vector<fs::path>& databases) {
  ClaimData out;
  std::set<std::string> seen;
  for (const auto& path : databases) {
    Store store(path, Database::Mode::ReadOnly, "--db");
    std::string sweep_name;
    if (store.db().has("sweep")) {
      auto name = store.db().prepare("SELECT name FROM sweep WHERE id = 1");
      if (name.step()) sweep_name = name.text(0);
    }
    auto st = store.db().prepare(
        "SELECT point_id, state, profile, kC, k_sigma, scene_json, sim_status, motility_class, "
        "shape, rd_pattern, analysis_json, t_reached FROM points ORDER BY ordinal");
    while (st.step()) {
      const std::string id = st.text(0);
      const bool ill_posed = st.text(6) == kIllPosed;
      if (st.text(1) != "finished" || (st.is_null(7) && !ill_posed)) {
        ++out.unfinished;
        continue;
      }
      if (!seen.insert(id).second) {
        ++out.duplicates;
        continue;
      }
      ClaimPoint p;
      p.point_id = id;
      p.sweep = sweep_name;
      p.profile = st.text(2);
      p.kC = st.real(3).value_or(0);
      p.k_sigma = st.real(4).value_or(0);
      const json scene = json::parse(st.text(5), nullptr, false);
      if (scene.is_object() && scene.contains("domain") && scene["domain"].is_object())
        p.L = scene["domain"].value("L", 0.0);
      p.perturbed = scene.is_object() && is_perturbed(scene);
      p.motility_class = ill_posed && st.is_null(7) ? std::string("ill_posed") : st.text(7);
      p.shape = st.text(8);
      p.rd_pattern = st.text(9);
      if (!st.is_null(10)) p.analysis = json::parse(st.text(10), nullptr, false);
      if (p.analysis.is_discarded()) p.analysis = json();
      if (p.analysis.is_object() && !st.is_null(11)) p.analysis["t_reached"] = *st.real(11);
      out.points.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace amoeba::sweep
