#include "sweep/refine/refine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace amoeba::sweep {

namespace {

double tidy12(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::stod(buf);
}

struct Scan {
  const RefineGrid& grid;
  const std::map<Node, std::string>& outcome;
  const std::set<Node>& pending;
  std::set<Node> needs;

  bool present(const Node& n) const { return outcome.count(n) || pending.count(n); }

  // The cell with lower-left corner (i, j) and side s (in finest units).
  void cell(int i, int j, int s) {
    const Node corners[] = {{i, j}, {i + s, j}, {i, j + s}, {i + s, j + s}};
    std::set<std::string> seen;
    for (const auto& c : corners) {
      const auto it = outcome.find(c);
      if (it == outcome.end()) return;  // a corner still running (or missing): wait for it
      seen.insert(it->second);
    }
    if (seen.size() == 1 || s == 1) return;
    const int h = s / 2;
    const Node children[] = {
        {i + h, j}, {i, j + h}, {i + h, j + h}, {i + s, j + h}, {i + h, j + s}};
    bool complete = true;
    for (const auto& c : children)
      if (!present(c)) {
        needs.insert(c);
        complete = false;
      }
    if (!complete) return;
    cell(i, j, h);
    cell(i + h, j, h);
    cell(i, j + h, h);
    cell(i + h, j + h, h);
  }
};

}  // namespace

std::vector<Node> refinement_needs(const RefineGrid& grid,
                                   const std::map<Node, std::string>& outcome,
                                   const std::set<Node>& pending) {
  Scan scan{grid, outcome, pending, {}};
  const int S = grid.stride();
  for (int a = 0; a + 1 < grid.nx; ++a)
    for (int b = 0; b + 1 < grid.ny; ++b) scan.cell(a * S, b * S, S);
  return {scan.needs.begin(), scan.needs.end()};
}

namespace {

// The lower-left corners of the cells of side s, lying within [lo, hi] x [lo', hi'] on a
// lattice of multiples of s from lo, that hold n: two along an axis where n is on an edge.
std::vector<Node> cells_holding(const Node& n, const Node& lo, const Node& hi, int s) {
  const auto along = [s](int v, int l, int h) {
    std::vector<int> out;
    const int below = v - (v - l) % s;
    for (int c : {below, below - s})
      if (c >= l && c + s <= h && v <= c + s && (out.empty() || out[0] != c)) out.push_back(c);
    return out;
  };
  std::vector<Node> out;
  for (int i : along(n.first, lo.first, hi.first))
    for (int j : along(n.second, lo.second, hi.second)) out.push_back({i, j});
  return out;
}

struct Descent {
  const std::map<Node, std::string>& outcome;
  const std::set<Node>& pending;
  const Node& n;

  // The answer of the cell (i, j, s) that holds n.
  Prediction cell(int i, int j, int s) const {
    const Node corners[] = {{i, j}, {i + s, j}, {i, j + s}, {i + s, j + s}};
    std::set<std::string> seen;
    for (const auto& c : corners) {
      const auto it = outcome.find(c);
      if (it == outcome.end())
        return {pending.count(c) ? Prediction::From::Pending : Prediction::From::Missing,
                std::nullopt, s};
      seen.insert(it->second);
    }
    if (seen.size() == 1) return {Prediction::From::AgreeingCell, *seen.begin(), s};
    if (s == 1) return {Prediction::From::Missing, std::nullopt, s};  // n is a corner: unreachable
    const int h = s / 2;
    std::optional<Prediction> best;
    for (const Node& c : cells_holding(n, {i, j}, {i + s, j + s}, h))
      best = better(best, cell(c.first, c.second, h));
    return *best;
  }

  // An answer beats none; between answers the smaller cell (two agreeing cells of one size
  // that both hold n share its edge, so they agree); between none, pending beats missing.
  static Prediction better(const std::optional<Prediction>& a, const Prediction& b) {
    if (!a) return b;
    if (a->outcome && b.outcome) return b.side < a->side ? b : *a;
    if (a->outcome || b.outcome) return a->outcome ? *a : b;
    return b.from == Prediction::From::Pending ? b : *a;
  }
};

}  // namespace

Prediction predict(const RefineGrid& grid, const std::map<Node, std::string>& outcome,
                   const std::set<Node>& pending, const Node& n) {
  if (const auto it = outcome.find(n); it != outcome.end())
    return {Prediction::From::Evaluated, it->second, 0};
  if (pending.count(n)) return {Prediction::From::Pending, std::nullopt, 0};
  const int S = grid.stride();
  if (n.first < 0 || n.second < 0 || n.first > (grid.nx - 1) * S || n.second > (grid.ny - 1) * S)
    return {};
  const Descent descent{outcome, pending, n};
  std::optional<Prediction> best;
  for (const Node& c : cells_holding(n, {0, 0}, {(grid.nx - 1) * S, (grid.ny - 1) * S}, S))
    best = Descent::better(best, descent.cell(c.first, c.second, S));
  return *best;
}

double lattice_value(const std::vector<double>& coarse, int levels, int i) {
  const int S = 1 << levels, k = i / S, r = i % S;
  if (r == 0) return coarse[k];
  return tidy12(coarse[k] + (coarse[k + 1] - coarse[k]) * static_cast<double>(r) / S);
}

int lattice_index(const std::vector<double>& coarse, int levels, double v) {
  const int S = 1 << levels;
  const double span = std::abs(coarse.back() - coarse.front());
  for (int i = 0; i <= (static_cast<int>(coarse.size()) - 1) * S; ++i)
    if (std::abs(lattice_value(coarse, levels, i) - v) <= 1e-9 * (span > 0 ? span : 1)) return i;
  return -1;
}

}  // namespace amoeba::sweep
