#include "sweep/refine_points.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "sweep/point_id.hpp"
#include "sweep/query.hpp"
#include "sweep/refine.hpp"

namespace amoeba::sweep {

using nlohmann::json;

namespace {

constexpr const char* kX = "/mechanics/k_sigma";
constexpr const char* kY = "/mechanics/kC";

std::vector<double> coarse_values(const Plan& plan, const std::string& pointer) {
  for (const auto& axis : plan.axes) {
    if (axis.pointer != pointer) continue;
    std::vector<double> v;
    for (const auto& value : axis.values)
      if (value.is_number()) v.push_back(value.get<double>());
    if (v.size() != axis.values.size()) return {};
    std::sort(v.begin(), v.end());
    return v;
  }
  return {};
}

struct Group {
  std::map<Node, std::string> outcome;
  std::set<Node> pending;
  json scene, axes;  // of one of its points: the template of new ones
};

}  // namespace

void check_refinable(const Plan& plan) {
  if (coarse_values(plan, kX).size() < 2 || coarse_values(plan, kY).size() < 2)
    throw BadInput("--refine: the sweep needs a kC and a k_sigma axis of at least two numbers each");
}

std::vector<Point> refinement_points(Database& db, const Plan& plan, int levels) {
  check_refinable(plan);
  const auto xs = coarse_values(plan, kX), ys = coarse_values(plan, kY);
  const Table t = select_points(
      db, {"state", "kC", "k_sigma", "axes_json", "scene_json", "motility_class"}, {});
  std::map<std::string, Group> groups;
  for (const auto& row : t.rows) {
    if (!std::holds_alternative<double>(row[1]) || !std::holds_alternative<double>(row[2])) continue;
    const Node n{lattice_index(xs, levels, std::get<double>(row[2])),
                 lattice_index(ys, levels, std::get<double>(row[1]))};
    if (n.first < 0 || n.second < 0) continue;  // not on this lattice (another sweep's point)
    json axes = json::parse(std::get<std::string>(row[3]));
    json others = axes;
    others.erase(kX);
    others.erase(kY);
    Group& g = groups[others.dump()];
    if (g.scene.is_null()) {
      g.scene = json::parse(std::get<std::string>(row[4]));
      g.axes = axes;
    }
    const std::string state = std::get<std::string>(row[0]);
    if (state == "finished" && std::holds_alternative<std::string>(row[5]))
      g.outcome[n] = std::get<std::string>(row[5]);
    else if (state == "failed")
      g.outcome[n] = "failed";
    else
      g.pending.insert(n);
  }
  const RefineGrid grid{static_cast<int>(xs.size()), static_cast<int>(ys.size()), levels};
  std::vector<Point> out;
  for (const auto& [key, g] : groups)
    for (const Node& n : refinement_needs(grid, g.outcome, g.pending)) {
      Point p{"", g.scene, g.axes};
      const double x = lattice_value(xs, levels, n.first), y = lattice_value(ys, levels, n.second);
      p.scene[json::json_pointer(kX)] = x;
      p.scene[json::json_pointer(kY)] = y;
      p.axes[kX] = x;
      p.axes[kY] = y;
      p.id = point_id(p.scene);
      out.push_back(std::move(p));
    }
  return out;
}

}  // namespace amoeba::sweep
