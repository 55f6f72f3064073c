#include "sweep/plan/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "analysis/analyze.hpp"
#include "input/json_parse.hpp"
#include "input/one_line.hpp"
#include "sweep/plan/plan_check.hpp"
#include "sweep/plan/point_id.hpp"
#include "sweep/plan/sweep_options.hpp"

namespace amoeba::sweep {

using nlohmann::json;

namespace {

// The axes the phase diagram is drawn over; any other scene key is named by its pointer.
const std::map<std::string, std::string> kAxisAliases = {{"kC", "/mechanics/kC"},
                                                         {"k_sigma", "/mechanics/k_sigma"},
                                                         {"profile", "/initial/profile"},
                                                         {"preset", "/preset"},
                                                         {"replicates", "/seed"}};

[[noreturn]] void fail(const std::string& path, const std::string& rule) {
  throw InputError(path + ": " + rule);
}

void only_keys(const json& obj, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : obj.items()) {
    if (allowed.count(key)) continue;
    std::string list;
    for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
    fail(path + "." + key, "unknown key (allowed: " + list + ")");
  }
}

json read_json_file(const std::filesystem::path& file, const std::string& path) {
  std::ifstream in(file);
  if (!in) fail(path, "cannot read file '" + file.string() + "'");
  try {
    return parse_json_file(file);
  } catch (const JsonError& e) {
    fail(path, "'" + file.string() + "': " + e.what());
  }
}

// The tokens of a JSON pointer, unescaped (~1 is /, ~0 is ~).
std::vector<std::string> tokens(const std::string& pointer) {
  std::vector<std::string> out;
  for (std::size_t at = 0; at < pointer.size();) {
    const std::size_t next = std::min(pointer.find('/', at + 1), pointer.size());
    std::string t = pointer.substr(at + 1, next - at - 1);
    for (std::size_t i; (i = t.find("~1")) != std::string::npos;) t.replace(i, 2, "/");
    for (std::size_t i; (i = t.find("~0")) != std::string::npos;) t.replace(i, 2, "~");
    out.push_back(std::move(t));
    at = next;
  }
  return out;
}

json::json_pointer parse_pointer(const std::string& text, const std::string& path) {
  try {
    return json::json_pointer(text);
  } catch (const json::exception&) {
    fail(path, "'" + text + "' is not a valid JSON pointer (e.g. /species/a/D)");
  }
}

void assign(json& scene, const json::json_pointer& ptr, const json& value,
            const std::string& path) {
  // nlohmann grows an array to whatever index is written (/cell/center/999999999 would take
  // gigabytes): only indices of existing elements may be set.
  const json* node = &scene;
  for (const auto& t : tokens(ptr.to_string())) {
    if (node->is_object()) {
      if (!node->contains(t)) break;
      node = &(*node)[t];
    } else if (node->is_array()) {
      const bool index = !t.empty() && t.size() <= 9 &&
                         t.find_first_not_of("0123456789") == std::string::npos &&
                         (t == "0" || t[0] != '0');
      if (!index || std::stoul(t) >= node->size())
        fail(path, "cannot set " + ptr.to_string() + " in the base scene ('" + t +
                       "' is not an index of the array there)");
      node = &(*node)[std::stoul(t)];
    } else {
      break;
    }
  }
  try {
    scene[ptr] = value;
  } catch (const json::exception&) {
    fail(path, "cannot set " + ptr.to_string() + " in the base scene (a parent is not an object)");
  }
}

// Removes an object key (a missing one is fine); false if the pointer leads into a non-object.
bool erase(json& scene, const json::json_pointer& ptr) {
  if (ptr.empty()) return false;
  try {
    if (!scene.contains(ptr)) return true;
    json& parent = scene[ptr.parent_pointer()];
    if (!parent.is_object()) return false;
    parent.erase(ptr.back());
    return true;
  } catch (const json::exception&) {
    return false;
  }
}

// Range values are rounded to 12 significant digits, so [0, 0.04, 3] and [0, 0.04, 5] give
// the same 0.02 (and the same point ids) whatever the floating-point path to it.
double tidy(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::stod(buf);
}

// Whole numbers small enough that their differences cannot overflow a long long.
bool small_integer(const json& v) {
  constexpr long long kLimit = 1LL << 53;
  return v.is_number_integer() &&
         (v.is_number_unsigned() ? v.get<unsigned long long>() <= kLimit
                                 : std::llabs(v.get<long long>()) <= kLimit);
}

constexpr long long kMaxSeed = 2147483647;  // the scene's seed range

// `replicates`: N (seeds 1..N) or the list of seeds of the initial perturbation's noise.
std::vector<json> replicate_seeds(const json& spec, const std::string& path) {
  const std::string rule = "must be a count in [1, " + std::to_string(kMaxAxisValues) +
                           "] or a list of seeds (integers in [0, 2147483647])";
  std::vector<json> seeds;
  if (small_integer(spec)) {
    const long long n = spec.get<long long>();
    if (n < 1 || n > kMaxAxisValues) fail(path, rule);
    for (long long k = 1; k <= n; ++k) seeds.emplace_back(k);
    return seeds;
  }
  if (!spec.is_array() || spec.empty()) fail(path, rule);
  for (const auto& v : spec)
    if (!small_integer(v) || v.get<long long>() < 0 || v.get<long long>() > kMaxSeed)
      fail(path, rule);
  return {spec.begin(), spec.end()};
}

std::vector<json> range_values(const json& r, const std::string& path) {
  const std::string rule =
      "must be [start, stop, count] with count in [1, " + std::to_string(kMaxAxisValues) + "]";
  if (!r.is_array() || r.size() != 3 || !r[0].is_number() || !r[1].is_number() ||
      !small_integer(r[2]) || r[2].get<long long>() < 1 || r[2].get<long long>() > kMaxAxisValues)
    fail(path, rule);
  const double start = r[0].get<double>(), stop = r[1].get<double>();
  const long long count = r[2].get<long long>();
  if (!std::isfinite(start) || !std::isfinite(stop)) fail(path, rule);
  if (count == 1) return {r[0]};
  // Integer endpoints with an integer step stay integers (e.g. /domain/N).
  const bool integral = small_integer(r[0]) && small_integer(r[1]) &&
                        (r[1].get<long long>() - r[0].get<long long>()) % (count - 1) == 0;
  std::vector<json> values;
  for (long long i = 0; i < count; ++i) {
    if (integral)
      values.emplace_back(r[0].get<long long>() +
                          i * (r[1].get<long long>() - r[0].get<long long>()) / (count - 1));
    else
      values.emplace_back(
          tidy(start + (stop - start) * static_cast<double>(i) / static_cast<double>(count - 1)));
  }
  return values;
}

Axis parse_axis(const std::string& name, const json& spec, const std::string& path) {
  Axis axis{name, "", {}};
  if (auto alias = kAxisAliases.find(name); alias != kAxisAliases.end())
    axis.pointer = alias->second;
  else if (!name.empty() && name[0] == '/')
    axis.pointer = parse_pointer(name, path).to_string();
  else
    fail(path,
         "unknown axis (use kC, k_sigma, profile, preset, replicates or a JSON pointer such as "
         "/species/a/D)");

  if (name == "replicates") {
    axis.values = replicate_seeds(spec, path);
  } else if (spec.is_array()) {
    if (spec.empty()) fail(path, "must list at least one value");
    if (spec.size() > kMaxAxisValues)
      fail(path, "lists " + std::to_string(spec.size()) + " values; at most " +
                     std::to_string(kMaxAxisValues) + " allowed");
    axis.values.assign(spec.begin(), spec.end());
  } else if (spec.is_object()) {
    only_keys(spec, path, {"range"});
    if (!spec.contains("range")) fail(path + ".range", "required key missing");
    axis.values = range_values(spec["range"], path + ".range");
  } else {
    fail(path, "must be a list of values or {\"range\": [start, stop, count]}");
  }
  std::set<std::string> seen;
  for (const auto& v : axis.values)
    if (!seen.insert(v.dump()).second) fail(path, "value " + v.dump() + " listed twice");
  return axis;
}

// With early stop the task must know each point's end, and looks must fall on snapshots.
void check_run_length(const Plan& plan, const analysis::RunLengthPolicy& policy) {
  const auto values_at = [&](const char* pointer) {
    for (const auto& axis : plan.axes)
      if (axis.pointer == pointer) return axis.values;
    // Each case's value, or the base's for a case without the key; discarded where neither
    // has it (a point that would not know it).
    const json::json_pointer ptr(pointer);
    const json base = plan.base.contains(ptr) ? plan.base[ptr] : json(json::value_t::discarded);
    std::vector<json> values;
    for (const auto& c : plan.cases) values.push_back(c.contains(pointer) ? c[pointer] : base);
    if (plan.cases.empty()) values.push_back(base);
    return values;
  };
  const auto ends = values_at("/time/end");
  if (std::any_of(ends.begin(), ends.end(), [](const json& e) { return e.is_discarded(); }))
    fail("sweep.run_length",
         "needs /time/end in the scene (base, set or an axis): the task "
         "must know where the run ends to stop it early or extend it");
  for (const auto& end : ends)
    if (!end.is_number() || !(end.get<double>() > 0))
      fail("sweep.run_length", "needs /time/end to be a number > 0, got " + end.dump());
  for (const auto& interval : values_at("/output/snapshot_interval")) {
    // Unset: the engine's default; not a number > 0: the engine says.
    if (!interval.is_number() || !(interval.get<double>() > 0)) continue;
    const double ratio = policy.check_interval / interval.get<double>();
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
      fail("sweep.run_length.check_interval", "must be a multiple of /output/snapshot_interval (" +
                                                  interval.dump() +
                                                  " s): a look is made at a snapshot");
    // The first look must already hold the snapshots the classifier needs.
    const long need = static_cast<long>(analysis::min_snapshots()) - 1;
    if (std::round(ratio) < static_cast<double>(need))
      fail("sweep.run_length.check_interval",
           "must be at least " + std::to_string(need) + " x /output/snapshot_interval (" +
               interval.dump() + " s): the first look needs " + std::to_string(need + 1) +
               " snapshots to classify");
  }
}

// `cases`: a list of parameter sets {pointer: value}. A case may not name an axis' key (the
// axis would overwrite it), and two cases may not be the same set (the same points twice).
std::vector<json> parse_cases(const json& spec, const Plan& plan,
                              const std::map<std::string, std::string>& axis_of) {
  const std::string rule = "must be a non-empty list of at most " + std::to_string(kMaxCases) +
                           " objects {JSON pointer: value}";
  if (!spec.is_array() || spec.empty() || spec.size() > kMaxCases) fail("sweep.cases", rule);
  std::vector<json> cases;
  std::map<std::string, std::size_t> seen;  // canonical dump -> index
  for (std::size_t i = 0; i < spec.size(); ++i) {
    const std::string path = "sweep.cases[" + std::to_string(i) + "]";
    if (!spec[i].is_object()) fail(path, rule);
    json parameters = json::object();
    for (const auto& [key, value] : spec[i].items()) {
      const std::string at = path + "." + key;
      if (key.empty() || key[0] != '/')
        fail(at, "must be a JSON pointer such as /mechanics/sigma0");
      const auto ptr = parse_pointer(key, at);
      if (auto axis = axis_of.find(ptr.to_string()); axis != axis_of.end())
        fail(at, "is the key of axis " + axis->second + ", which would overwrite it");
      if (value.is_null()) fail(at, "must be a value (a case sets keys; `set` removes them)");
      json probe = plan.base;
      assign(probe, ptr, value, at);
      parameters[ptr.to_string()] = value;
    }
    if (auto [it, fresh] = seen.emplace(parameters.dump(), i); !fresh)
      fail(path, "is the same parameter set as cases[" + std::to_string(it->second) + "]");
    cases.push_back(std::move(parameters));
  }
  return cases;
}

}  // namespace

json parameter_set(const json& axes) {
  json set = json::object();
  if (!axes.is_object()) return set;
  for (auto it = axes.begin(); it != axes.end(); ++it) {
    bool diagram = false;
    for (const char* name : {"kC", "k_sigma", "profile", "replicates"})
      diagram = diagram || kAxisAliases.at(name) == it.key();
    if (!diagram) set[it.key()] = it.value();
  }
  return set;
}

Limits parse_limits(const json& spec, const std::string& path) {
  if (!spec.is_object()) fail(path, "must be an object");
  const Reader r(spec, path, nullptr, sweep_options()->at("limits").block.get());
  Limits limits;
  limits.timeout_s = r.read_number("timeout_s");
  limits.max_retries = r.read_integer("max_retries");
  if (r.has("memory_mb")) limits.memory_mb = r.read_integer("memory_mb");
  r.finish();
  return limits;
}

analysis::RunLengthPolicy parse_run_length(const json& spec, const std::string& path) {
  if (!spec.is_object()) fail(path, "must be an object");
  return read_run_length(
      Reader(spec, path, nullptr, sweep_options()->at("run_length").block.get()));
}

Plan parse_plan(const json& doc, const std::filesystem::path& folder,
                const std::string& default_name) {
  if (!doc.is_object()) fail("sweep", "must be a JSON object");
  const Reader root(doc, "sweep", nullptr, sweep_options().get());
  Plan plan;
  plan.name = root.has("name") ? root.read_string("name") : default_name;
  if (root.has("description")) root.read_string("description");

  const auto& base = root.raw("base");
  if (base.is_string()) {
    const std::filesystem::path file = folder / base.get<std::string>();
    plan.base = read_json_file(file, "sweep.base");
  } else {
    plan.base = base;
  }
  if (!plan.base.is_object())
    fail("sweep.base", "must be a scene object or the path of a scene file holding one");

  // The accuracy preset of every point; `set` and axes may still override single settings.
  if (root.has("preset")) plan.base["preset"] = root.read_choice("preset");
  if (root.has("set")) {
    const json& set = root.raw("set");
    if (!set.is_object()) fail("sweep.set", "must be an object {JSON pointer: value}");
    for (const auto& [key, value] : set.items()) {
      const std::string path = "sweep.set." + key;
      const auto ptr = parse_pointer(key, path);
      // null removes a key, e.g. /initial/levels when the axes choose /initial/profile.
      if (!value.is_null())
        assign(plan.base, ptr, value, path);
      else if (!erase(plan.base, ptr))
        fail(path, "null removes an object key; " + ptr.to_string() + " is not one");
    }
  }

  const json& axes = root.raw("axes");
  if (!axes.is_object()) fail("sweep.axes", "must be an object {axis: values}");
  std::map<std::string, std::string> owner;  // pointer -> axis name, to catch aliases
  double points = 1;
  for (const auto& [name, spec] : axes.items()) {
    const std::string path = "sweep.axes." + name;
    Axis axis = parse_axis(name, spec, path);
    if (auto [it, fresh] = owner.emplace(axis.pointer, name); !fresh)
      fail(path, "same scene key " + axis.pointer + " as axis " + it->second);
    json probe = plan.base;
    assign(probe, json::json_pointer(axis.pointer), axis.values.front(), path);
    points *= static_cast<double>(axis.values.size());
    if (points > kMaxPoints)
      fail(path, "the axes give more than " + std::to_string(kMaxPoints) + " points");
    plan.axes.push_back(std::move(axis));
  }

  if (root.has("cases")) {
    plan.cases = parse_cases(root.raw("cases"), plan, owner);
    points *= static_cast<double>(plan.cases.size());
    if (points > kMaxPoints)
      fail("sweep.cases",
           "the cases and axes give more than " + std::to_string(kMaxPoints) + " points");
  }

  // Replicates differ only in the seed of the initial noise: without noise they would be
  // one run several times.
  for (const auto& axis : plan.axes) {
    if (axis.name != "replicates") continue;
    const json::json_pointer noise("/initial/perturbation/noise");
    bool noisy = plan.base.contains(noise) && plan.base[noise].is_number() &&
                 plan.base[noise].get<double>() > 0;
    for (const auto& other : plan.axes)
      noisy = noisy || other.pointer.rfind("/initial/perturbation", 0) == 0 ||
              other.pointer == "/initial";
    if (!noisy)
      fail("sweep.axes.replicates",
           "the scene's initial perturbation has no noise (/initial/perturbation/noise > 0), so "
           "every replicate would be the same run");
  }

  if (root.has("limits")) plan.limits = parse_limits(root.raw("limits"), "sweep.limits");
  if (root.has("run_length")) {
    plan.limits.run_length = parse_run_length(root.raw("run_length"), "sweep.run_length");
    check_run_length(plan, *plan.limits.run_length);
  }
  root.finish();
  return plan;
}

Plan load_plan(const std::filesystem::path& file) {
  json doc = read_json_file(file, "sweep");
  Plan plan = parse_plan(doc, file.parent_path(), file.stem().string());
  plan.document = std::move(doc);
  check_scene_keys(plan, plan.document);
  return plan;
}

std::vector<Point> Plan::points() const {
  std::vector<Point> out;
  const std::vector<json> sets = cases.empty() ? std::vector<json>{json::object()} : cases;
  for (const json& parameters : sets) {
    std::vector<std::size_t> index(axes.size(), 0);
    for (;;) {
      Point p{"", base, json::object()};
      for (const auto& [pointer, v] : parameters.items()) {
        p.scene[json::json_pointer(pointer)] = v;
        p.axes[pointer] = v;
      }
      for (std::size_t a = 0; a < axes.size(); ++a) {
        const json& v = axes[a].values[index[a]];
        p.scene[json::json_pointer(axes[a].pointer)] = v;
        p.axes[axes[a].pointer] = v;
      }
      p.id = point_id(p.scene);
      out.push_back(std::move(p));
      // Odometer increment, last axis fastest.
      std::size_t a = axes.size();
      while (a > 0 && ++index[a - 1] == axes[a - 1].values.size()) index[--a] = 0;
      if (a == 0) break;
    }
  }
  return out;
}

}  // namespace amoeba::sweep
