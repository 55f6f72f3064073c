#include "sweep/plan/plan_check.hpp"

#include <algorithm>
#include <string>

#include "analysis/analyze.hpp"
#include "input/input_error.hpp"
#include "scene/runner.hpp"
#include "scene/scene_schema.hpp"

namespace amoeba::sweep {

using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& rule) {
  throw InputError(path + ": " + rule);
}

std::vector<std::string> tokens_of(json::json_pointer ptr) {
  std::vector<std::string> out;
  for (; !ptr.empty(); ptr = ptr.parent_pointer()) out.insert(out.begin(), ptr.back());
  return out;
}

std::string pointer_of(const std::vector<std::string>& tokens) {
  json::json_pointer out;
  for (const auto& t : tokens) out /= t;
  return out.to_string();
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// "did you mean /mechanics/kC" for a near miss, else the keys declared there.
std::string hint(const Block& block, std::vector<std::string> tokens, std::size_t at) {
  const std::string& given = tokens[at];
  const Option* best = nullptr;
  std::size_t best_distance = 0;
  std::string keys;
  for (const Option& o : block.options()) {
    const std::size_t d = edit_distance(given, o.key);
    if (!best || d < best_distance) {
      best = &o;
      best_distance = d;
    }
    keys += (keys.empty() ? "" : ", ") + o.key;
  }
  if (best && best_distance <= std::max<std::size_t>(2, given.size() / 3)) {
    tokens[at] = best->key;
    return "did you mean " + pointer_of(tokens) + "?";
  }
  return "declared there: " + keys;
}

// Refuses a pointer that names no key of the scene schema (scene/scene_schema.cpp).
void check_declared(const std::string& pointer, const std::string& path) {
  const auto tokens = tokens_of(json::json_pointer(pointer));
  const auto root = scene_options();
  const Block* block = root.get();
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const Option* o = block->find(tokens[i]);
    if (!o) fail(path, pointer + " names no key of the scene (" + hint(*block, tokens, i) + ")");
    if (i + 1 == tokens.size()) return;
    const std::string here = pointer_of({tokens.begin(), tokens.begin() + long(i) + 1});
    const std::string& next = tokens[i + 1];
    const bool index = !next.empty() && next.find_first_not_of("0123456789") == std::string::npos;
    switch (o->kind) {
      case Option::Kind::object:
        block = o->block.get();
        break;
      case Option::Kind::list:  // an element, then its keys
        if (!index) fail(path, pointer + ": " + here + " is a list; '" + next + "' is no index");
        if (i + 2 == tokens.size()) return;
        block = o->block.get();
        ++i;
        break;
      case Option::Kind::numbers:
        if (!index || std::stoull(next.substr(0, 9)) >= o->count || i + 2 != tokens.size())
          fail(path,
               pointer + ": " + here + " is an array of " + std::to_string(o->count) + " numbers");
        return;
      case Option::Kind::any:
        return;  // free form below, checked by whoever reads it
      default:
        fail(path, pointer + ": " + here + " is a single value, it has no key '" + next + "'");
    }
  }
}

// The scene key an engine message names ("scene.mechanics.kC: must be ..." -> its path).
std::string engine_key(const std::string& message) {
  return message.substr(0, message.find(": "));
}

// The dotted path the engine names a pointer by (/mechanics/kC -> scene.mechanics.kC).
std::string dotted(const std::string& pointer) {
  std::string out = "scene";
  for (const auto& t : tokens_of(json::json_pointer(pointer))) out += "." + t;
  return out;
}

bool covers(const std::string& pointer, const std::string& key) {
  const std::string d = dotted(pointer);
  return key == d || key.rfind(d + ".", 0) == 0 || key.rfind(d + "[", 0) == 0;
}

// The sweep key that set a scene key of point p: an axis, p's case, a `set` entry, or the base.
std::string sweep_key(const Plan& plan, const Point& p, const std::string& key) {
  for (const auto& axis : plan.axes)
    if (covers(axis.pointer, key)) return "sweep.axes." + axis.name;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    bool mine = true;  // p's case: every key of the case has the case's value in p
    for (const auto& [pointer, value] : plan.cases[i].items())
      mine = mine && p.axes.contains(pointer) && p.axes[pointer] == value;
    if (!mine) continue;
    for (const auto& [pointer, value] : plan.cases[i].items())
      if (covers(pointer, key)) return "sweep.cases[" + std::to_string(i) + "]." + pointer;
  }
  if (plan.document.contains("set") && plan.document["set"].is_object())
    for (const auto& [pointer, value] : plan.document["set"].items())
      if (covers(pointer, key)) return "sweep.set." + pointer;
  return "sweep.base";
}

// "kC=0.02, k_sigma=-0.03": the point by its axis values.
std::string point_name(const Plan& plan, const Point& p) {
  std::string out;
  for (const auto& [pointer, value] : p.axes.items()) {
    std::string name = pointer;
    for (const auto& axis : plan.axes)
      if (axis.pointer == pointer) name = axis.name;
    out += (out.empty() ? "" : ", ") + name + "=" + value.dump();
  }
  return out.empty() ? "the only point" : "point " + out;
}

}  // namespace

void check_scene_keys(const Plan& plan, const json& doc) {
  const std::string where = doc.contains("base") && doc["base"].is_string()
                                ? " '" + doc["base"].get<std::string>() + "'"
                                : "";
  // A sweep file given as base would otherwise fail at every point with an unknown key.
  if (plan.base.contains("axes") || plan.base.contains("base"))
    fail("sweep.base", "is a sweep file" + where +
                           ", not a scene (the base is the scene every "
                           "point starts from, e.g. engine/scenes/motile.json)");
  if (doc.contains("set"))
    for (const auto& [pointer, value] : doc["set"].items())
      check_declared(pointer, "sweep.set." + pointer);
  for (const auto& axis : plan.axes) check_declared(axis.pointer, "sweep.axes." + axis.name);
  for (std::size_t i = 0; i < plan.cases.size(); ++i)
    for (const auto& [pointer, value] : plan.cases[i].items())
      check_declared(pointer, "sweep.cases[" + std::to_string(i) + "]." + pointer);
  // With every pointer declared, an unknown top-level key came with the base.
  const auto root = scene_options();
  for (const auto& [key, value] : plan.base.items())
    if (!root->find(key))
      fail("sweep.base", "is not a scene" + where + ": '" + key + "' is no scene key (" +
                             hint(*root, {key}, 0) + ")");
}

void check_points(const Plan& plan, const std::vector<Point>& points,
                  const std::filesystem::path& runs_dir) {
  const std::size_t need = analysis::min_snapshots();
  for (const auto& p : points) {
    Scene scene;
    try {
      scene = validate_scene(p.scene, (runs_dir / p.id).string());
    } catch (const InputError& e) {
      const std::string message = e.what();
      fail(sweep_key(plan, p, engine_key(message)), "at " + point_name(plan, p) + ": " + message);
    }
    const double end = scene.time.end, interval = scene.output.snapshot_interval;
    const std::size_t have = analysis::window_snapshots(end, interval);
    if (have < need) {
      std::string key = sweep_key(plan, p, "scene.time.end");
      if (key == "sweep.base") key = sweep_key(plan, p, "scene.output.snapshot_interval");
      fail(key, "at " + point_name(plan, p) + ": time.end " + json(end).dump() +
                    " s at output.snapshot_interval " + json(interval).dump() + " s gives " +
                    std::to_string(have) + " snapshots; the classifier needs at least " +
                    std::to_string(need));
    }
  }
}

}  // namespace amoeba::sweep
