#include "sweep/refine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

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
    const Node children[] = {{i + h, j}, {i, j + h}, {i + h, j + h}, {i + s, j + h}, {i + h, j + s}};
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

std::vector<Node> refinement_needs(const RefineGrid& grid, const std::map<Node, std::string>& outcome,
                                   const std::set<Node>& pending) {
  Scan scan{grid, outcome, pending, {}};
  const int S = grid.stride();
  for (int a = 0; a + 1 < grid.nx; ++a)
    for (int b = 0; b + 1 < grid.ny; ++b) scan.cell(a * S, b * S, S);
  return {scan.needs.begin(), scan.needs.end()};
}

Prediction predict(const RefineGrid& grid, const std::map<Node, std::string>& outcome, const Node& n) {
  if (const auto it = outcome.find(n); it != outcome.end())
    return {Prediction::From::Evaluated, it->second, 0};
  const int S = grid.stride();
  if (n.first < 0 || n.second < 0 || n.first > (grid.nx - 1) * S || n.second > (grid.ny - 1) * S)
    return {};
  // The coarse cell holding n (a node on the last line belongs to the cell before it).
  int i = std::min(n.first / S, grid.nx - 2) * S, j = std::min(n.second / S, grid.ny - 2) * S;
  for (int s = S;; s /= 2) {
    const Node corners[] = {{i, j}, {i + s, j}, {i, j + s}, {i + s, j + s}};
    std::set<std::string> seen;
    for (const auto& c : corners) {
      const auto it = outcome.find(c);
      if (it == outcome.end()) return {Prediction::From::Incomplete, std::nullopt, s};
      seen.insert(it->second);
    }
    if (seen.size() == 1) return {Prediction::From::AgreeingCell, *seen.begin(), s};
    if (s == 1) return {Prediction::From::Incomplete, std::nullopt, s};  // n is a corner: unreachable
    // Into the child holding n (on a shared edge either child holds it).
    if (n.first - i >= s / 2) i += s / 2;
    if (n.second - j >= s / 2) j += s / 2;
  }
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
