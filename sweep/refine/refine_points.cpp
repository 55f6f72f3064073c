#include "sweep/refine/refine_points.hpp"

#include <algorithm>

#include "sweep/plan/point_id.hpp"
#include "sweep/store/point_state.hpp"
#include "sweep/store/query.hpp"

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

}  // namespace

void check_refinable(const Plan& plan, const std::string& option) {
  if (coarse_values(plan, kX).size() < 2 || coarse_values(plan, kY).size() < 2)
    throw InputError(option +
                     ": the sweep needs a kC and a k_sigma axis of at least two numbers each");
}

Plan refinement_plan(Store& store, const std::string& option) {
  const auto summary = store.sweep_summary();
  const auto document = store.sweep_document();
  if (!summary || !document) throw InputError(option + ": the database holds no sweep");
  const std::string& file = (*summary)[1];
  Plan plan;
  try {
    plan = load_plan(file);
  } catch (const InputError& e) {
    throw InputError(option + ": the sweep file it was started from, " + file +
                     ", does not load (" + e.what() + ")");
  }
  if (plan.document != *document)
    throw InputError(option + ": the sweep file it was started from, " + file +
                     ", has changed since; refinement needs its axes as they were");
  check_refinable(plan, option);
  return plan;
}

RefineGrid RefineLattice::grid() const {
  return {static_cast<int>(xs.size()), static_cast<int>(ys.size()), levels};
}

Node RefineLattice::node_of(double kC, double k_sigma) const {
  return {lattice_index(xs, levels, k_sigma), lattice_index(ys, levels, kC)};
}

double RefineLattice::kC(const Node& n) const {
  return lattice_value(ys, levels, n.second);
}
double RefineLattice::k_sigma(const Node& n) const {
  return lattice_value(xs, levels, n.first);
}

RefineLattice refinement_lattice(const Plan& plan, int levels) {
  check_refinable(plan);
  return {coarse_values(plan, kX), coarse_values(plan, kY), levels};
}

std::string refinement_group_key(const json& axes) {
  json others = axes;
  others.erase(kX);
  others.erase(kY);
  return others.dump();
}

std::map<std::string, RefineGroup> refinement_groups(Database& db, const RefineLattice& lattice) {
  const Table t = select_points(
      db, {"state", "kC", "k_sigma", "axes_json", "scene_json", "motility_class"}, {});
  std::map<std::string, RefineGroup> groups;
  for (const auto& row : t.rows) {
    if (!std::holds_alternative<double>(row[1]) || !std::holds_alternative<double>(row[2]))
      continue;
    const Node n = lattice.node_of(std::get<double>(row[1]), std::get<double>(row[2]));
    if (n.first < 0 || n.second < 0) continue;  // not on this lattice (another sweep's point)
    json axes = json::parse(std::get<std::string>(row[3]));
    RefineGroup& g = groups[refinement_group_key(axes)];
    if (g.scene.is_null()) {
      g.scene = json::parse(std::get<std::string>(row[4]));
      g.axes = std::move(axes);
    }
    const PointState state = point_state_from_string(std::get<std::string>(row[0]));
    if (state == PointState::Finished && std::holds_alternative<std::string>(row[5]))
      g.outcome[n] = std::get<std::string>(row[5]);
    else if (state == PointState::Failed)
      g.outcome[n] = "failed";
    else
      g.pending.insert(n);
  }
  return groups;
}

Point refinement_point(const RefineGroup& group, const RefineLattice& lattice, const Node& n) {
  Point p{"", group.scene, group.axes};
  const double x = lattice.k_sigma(n), y = lattice.kC(n);
  p.scene[json::json_pointer(kX)] = x;
  p.scene[json::json_pointer(kY)] = y;
  p.axes[kX] = x;
  p.axes[kY] = y;
  p.id = point_id(p.scene);
  return p;
}

std::vector<Point> refinement_points(Database& db, const Plan& plan, int levels) {
  const RefineLattice lattice = refinement_lattice(plan, levels);
  std::vector<Point> out;
  for (const auto& [key, g] : refinement_groups(db, lattice))
    for (const Node& n : refinement_needs(lattice.grid(), g.outcome, g.pending))
      out.push_back(refinement_point(g, lattice, n));
  return out;
}

}  // namespace amoeba::sweep
