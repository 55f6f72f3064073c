#pragma once
// Adaptive refinement of a categorical phase diagram: a cell of the (k_sigma, kC) grid whose
// four corners carry different outcomes is split in four, and its five new points are run;
// a split cell's children are examined in turn, down to `levels` halvings of the coarse
// spacing. Cells whose corners agree are left alone (a border that enters and leaves a cell
// between two corners is not seen: the coarse grid must be fine enough for that).
// Pure: lattice coordinates in, lattice coordinates out; the sweep maps them to points.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace amoeba::sweep {

// A node of the finest lattice: (i, j) along x (k_sigma) and y (kC); coarse node k is at
// k * 2^levels.
using Node = std::pair<int, int>;

// The deepest refinement asked for: each level can quadruple the points near a border.
constexpr int kMaxRefineLevels = 6;

struct RefineGrid {
  int nx = 0, ny = 0;  // coarse nodes along x and y (>= 2 each)
  int levels = 0;      // halvings of the coarse spacing
  int stride() const { return 1 << levels; }
};

// The nodes to evaluate next, given every node evaluated so far (`outcome`: its class, or
// "failed") and those present but not finished yet (`pending`, whose cells wait). Nodes already
// known or pending are never returned; an empty result means the refinement is complete.
std::vector<Node> refinement_needs(const RefineGrid& grid,
                                   const std::map<Node, std::string>& outcome,
                                   const std::set<Node>& pending);

// What a refined diagram says at node n of the finest lattice: the outcome evaluated there, or
// else that of the smallest cell containing n whose corners agree (a cell refinement left
// alone: the answer a uniform grid of the finest spacing is checked against). A node on an
// edge is in the cells on both sides, and the smaller answer wins. No answer while n or a cell
// on the way down has a corner still running (`pending`), or one never added (a diagram refined
// to fewer levels than the grid's). A node in a finest cell whose corners differ is one of
// those corners, so it is always evaluated.
struct Prediction {
  enum class From { Evaluated, AgreeingCell, Pending, Missing };
  From from = From::Missing;
  std::optional<std::string> outcome;  // Evaluated, AgreeingCell
  int side = 0;                        // AgreeingCell: the cell's side in finest units
};
Prediction predict(const RefineGrid& grid, const std::map<Node, std::string>& outcome,
                   const std::set<Node>& pending, const Node& n);

// The coordinate of lattice index i between sorted coarse values, rounded to 12 significant
// digits (as axis ranges are), so that a point's value and its id do not depend on the path.
double lattice_value(const std::vector<double>& coarse, int levels, int i);

// The lattice index of value v, or -1 if v is not on the lattice (relative 1e-9).
int lattice_index(const std::vector<double>& coarse, int levels, double v);

}  // namespace amoeba::sweep
