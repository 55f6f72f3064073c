#pragma once
// `amoeba sweep --refine LEVELS`: the new points adaptive refinement (refine.hpp) asks for,
// from what the database holds. Each group of points that differ only in kC and k_sigma (one
// initial profile, one value of every other axis) is refined on its own lattice. Idempotent:
// called again on the same database it returns only what is still missing, so a killed sweep
// resumes its refinement where it stopped.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "sweep/plan/plan.hpp"
#include "sweep/refine/refine.hpp"
#include "sweep/store/sqlite.hpp"
#include "sweep/store/store.hpp"

namespace amoeba::sweep {

// Throws InputError, naming `option`, unless the plan has kC and k_sigma axes of at least two
// numbers each.
void check_refinable(const Plan& plan, const std::string& option = "--refine");

// The plan whose coarse axes a database's refinement is on: the sweep file it was started
// from, which must still read as it did then (else its lattice would silently move).
// InputError names `option`.
Plan refinement_plan(Store& store, const std::string& option = "--refine");

// The refinement lattice of a plan: its sorted kC and k_sigma values, `levels` halvings.
struct RefineLattice {
  std::vector<double> xs, ys;  // k_sigma, kC
  int levels = 0;
  RefineGrid grid() const;
  Node node_of(double kC, double k_sigma) const;  // a component is -1 off the lattice
  double kC(const Node& n) const;
  double k_sigma(const Node& n) const;
};
RefineLattice refinement_lattice(const Plan& plan, int levels);

// The points of one group on the lattice.
struct RefineGroup {
  std::map<Node, std::string> outcome;  // finished (its class) or "failed"
  std::set<Node> pending;               // present, not finished
  nlohmann::json scene, axes;           // of one of its points: the template of new ones
};

// The group a point belongs to: its axis values but kC and k_sigma.
std::string refinement_group_key(const nlohmann::json& axes);

// Every group of the database's points on the lattice (points off it are another sweep's).
std::map<std::string, RefineGroup> refinement_groups(Database& db, const RefineLattice& lattice);

// The point of a group at node n (its scene is the group's with n's kC and k_sigma).
Point refinement_point(const RefineGroup& group, const RefineLattice& lattice, const Node& n);

std::vector<Point> refinement_points(Database& db, const Plan& plan, int levels);

}  // namespace amoeba::sweep
