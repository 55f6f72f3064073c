// Adaptive refinement on a synthetic classifier with a known border (kC = 0.35 + 0.3 k_sigma^2
// on the unit square): the border is bracketed at the finest spacing everywhere, by exactly the
// nodes the definition asks for, far fewer than the uniform grid of that spacing; a cell waits
// for a corner that is still running. What the refined diagram predicts at every node of the
// finest lattice: exact for a straight border (both sides convex), wrong exactly on an island
// the coarse grid cannot see.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "sweep/refine/refine.hpp"

namespace {

using namespace amoeba::sweep;

constexpr int kCoarse = 9, kLevels = 2, kStride = 1 << kLevels, kFine = (kCoarse - 1) * kStride;

std::vector<double> unit_axis() {
  std::vector<double> v;
  for (int k = 0; k < kCoarse; ++k) v.push_back(k / double(kCoarse - 1));
  return v;
}

std::string truth(const Node& n) {
  const auto axis = unit_axis();
  const double x = lattice_value(axis, kLevels, n.first),
               y = lattice_value(axis, kLevels, n.second);
  return y > 0.35 + 0.3 * x * x ? "persistent_runner" : "stationary";
}

// The nodes refinement must evaluate, by definition: the corners of every coarse cell, and
// the corners of the four children of every examined cell whose corners differ.
std::set<Node> by_definition() {
  std::set<Node> nodes;
  std::vector<std::tuple<int, int, int>> cells;
  for (int a = 0; a + 1 < kCoarse; ++a)
    for (int b = 0; b + 1 < kCoarse; ++b) cells.emplace_back(a * kStride, b * kStride, kStride);
  while (!cells.empty()) {
    auto [i, j, s] = cells.back();
    cells.pop_back();
    const Node corners[] = {{i, j}, {i + s, j}, {i, j + s}, {i + s, j + s}};
    std::set<std::string> seen;
    for (const auto& c : corners) {
      nodes.insert(c);
      seen.insert(truth(c));
    }
    if (seen.size() > 1 && s > 1)
      for (int di : {0, s / 2})
        for (int dj : {0, s / 2}) cells.emplace_back(i + di, j + dj, s / 2);
  }
  return nodes;
}

TEST(Refine, BracketsAKnownBorderAtTheFinestSpacingWithTheExpectedEvaluations) {
  const RefineGrid grid{kCoarse, kCoarse, kLevels};
  std::map<Node, std::string> outcome;
  for (int a = 0; a < kCoarse; ++a)
    for (int b = 0; b < kCoarse; ++b)
      outcome[{a * kStride, b * kStride}] = truth({a * kStride, b * kStride});
  int rounds = 0;
  for (;;) {
    const auto needs = refinement_needs(grid, outcome, {});
    if (needs.empty()) break;
    for (const auto& n : needs) {
      ASSERT_FALSE(outcome.count(n)) << "asked twice for " << n.first << "," << n.second;
      outcome[n] = truth(n);
    }
    ++rounds;
  }
  EXPECT_EQ(rounds, kLevels);
  std::set<Node> evaluated;
  for (const auto& [n, c] : outcome) evaluated.insert(n);
  EXPECT_EQ(evaluated, by_definition());
  // Every finest cell the border crosses has all four corners evaluated.
  int crossed = 0;
  for (int i = 0; i < kFine; ++i)
    for (int j = 0; j < kFine; ++j) {
      const Node corners[] = {{i, j}, {i + 1, j}, {i, j + 1}, {i + 1, j + 1}};
      std::set<std::string> seen;
      for (const auto& c : corners) seen.insert(truth(c));
      if (seen.size() == 1) continue;
      ++crossed;
      for (const auto& c : corners) EXPECT_TRUE(outcome.count(c)) << i << "," << j;
    }
  EXPECT_GT(crossed, kFine - 1);  // the border spans the whole width
  const int uniform = (kFine + 1) * (kFine + 1);
  EXPECT_LT(static_cast<int>(outcome.size()), uniform / 3)
      << outcome.size() << " evaluations against " << uniform << " on the uniform fine grid";
}

// Refines to completion under `truth_of`; returns every outcome evaluated.
template <class Truth>
std::map<Node, std::string> refine_fully(const Truth& truth_of) {
  const RefineGrid grid{kCoarse, kCoarse, kLevels};
  std::map<Node, std::string> outcome;
  for (int a = 0; a < kCoarse; ++a)
    for (int b = 0; b < kCoarse; ++b)
      outcome[{a * kStride, b * kStride}] = truth_of(Node{a * kStride, b * kStride});
  for (auto needs = refinement_needs(grid, outcome, {}); !needs.empty();
       needs = refinement_needs(grid, outcome, {}))
    for (const auto& n : needs) outcome[n] = truth_of(n);
  return outcome;
}

TEST(Refine, PredictsEveryFineNodeOfAStraightBorderExactly) {
  const auto axis = unit_axis();
  const auto line = [&](const Node& n) {
    const double x = lattice_value(axis, kLevels, n.first),
                 y = lattice_value(axis, kLevels, n.second);
    return y > 0.3 + 0.4 * x ? "persistent_runner" : "stationary";
  };
  const auto outcome = refine_fully(line);
  const RefineGrid grid{kCoarse, kCoarse, kLevels};
  int evaluated = 0, from_cells = 0;
  for (int i = 0; i <= kFine; ++i)
    for (int j = 0; j <= kFine; ++j) {
      const Prediction p = predict(grid, outcome, {}, {i, j});
      ASSERT_TRUE(p.outcome) << i << "," << j;
      EXPECT_EQ(*p.outcome, line({i, j})) << i << "," << j;
      if (p.from == Prediction::From::Evaluated) {
        ++evaluated;
      } else {
        ASSERT_EQ(p.from, Prediction::From::AgreeingCell);
        ++from_cells;
      }
    }
  EXPECT_GT(from_cells, 2 * evaluated);  // most of the fine grid comes free
}

TEST(Refine, AnIslandInsideACoarseCellIsMissedAndPredictedWrongExactlyThere) {
  const auto axis = unit_axis();
  // A disk well inside the coarse cell [0.5, 0.625] x [0.25, 0.375], touching none of its
  // corners: every coarse corner is stationary, so nothing is split.
  const auto island = [&](const Node& n) {
    const double x = lattice_value(axis, kLevels, n.first),
                 y = lattice_value(axis, kLevels, n.second);
    return std::hypot(x - 0.5625, y - 0.3125) < 0.05 ? "circular_runner" : "stationary";
  };
  const auto outcome = refine_fully(island);
  EXPECT_EQ(outcome.size(), static_cast<std::size_t>(kCoarse * kCoarse));
  const RefineGrid grid{kCoarse, kCoarse, kLevels};
  int wrong = 0;
  for (int i = 0; i <= kFine; ++i)
    for (int j = 0; j <= kFine; ++j) {
      const Prediction p = predict(grid, outcome, {}, {i, j});
      ASSERT_TRUE(p.outcome);
      if (*p.outcome == island({i, j})) continue;
      ++wrong;
      EXPECT_EQ(p.from, Prediction::From::AgreeingCell);
      EXPECT_EQ(p.side, kStride);
      EXPECT_EQ(*p.outcome, "stationary");
    }
  // The island holds the 3 x 3 fine nodes round its centre (i 18, j 10; spacing 1/32).
  EXPECT_EQ(wrong, 9);
  EXPECT_EQ(std::string(island({18, 10})), "circular_runner");
}

TEST(Refine, APredictionWaitsForCornersAndAnswersOnTheLastLine) {
  const RefineGrid grid{2, 2, 1};
  std::map<Node, std::string> outcome{{{0, 0}, "a"}, {{2, 0}, "b"}, {{0, 2}, "a"}, {{2, 2}, "a"}};
  // Corners differ and the children were never added (refined to fewer levels): no answer.
  EXPECT_EQ(predict(grid, outcome, {}, {1, 1}).from, Prediction::From::Missing);
  EXPECT_FALSE(predict(grid, outcome, {}, {1, 1}).outcome);
  // The node itself still running.
  EXPECT_EQ(predict(grid, outcome, {{1, 1}}, {1, 1}).from, Prediction::From::Pending);
  // The children still running: pending.
  const std::set<Node> children{{1, 0}, {0, 1}, {1, 1}, {2, 1}, {1, 2}};
  EXPECT_EQ(predict(grid, outcome, children, {1, 1}).from, Prediction::From::Pending);
  EXPECT_EQ(predict(grid, outcome, {}, {2, 0}).outcome, "b");
  EXPECT_EQ(predict(grid, outcome, {}, {2, 0}).from, Prediction::From::Evaluated);
  EXPECT_FALSE(predict(grid, outcome, {}, {3, 0}).outcome);  // off the lattice
  for (const Node& c : children) outcome[c] = "a";
  EXPECT_EQ(predict(grid, outcome, {}, {1, 1}).from, Prediction::From::Evaluated);
  // A 3 x 3 coarse grid: a node on the last line belongs to the last cell.
  const RefineGrid three{3, 3, 1};
  std::map<Node, std::string> flat;
  for (int a = 0; a <= 4; a += 2)
    for (int b = 0; b <= 4; b += 2) flat[{a, b}] = "a";
  const Prediction edge = predict(three, flat, {}, {4, 3});
  EXPECT_EQ(edge.from, Prediction::From::AgreeingCell);
  EXPECT_EQ(edge.outcome, "a");
  EXPECT_EQ(edge.side, 2);
}

// A node on the edge between a coarse cell left alone (all A) and a split neighbour whose
// refinement found B along that edge: the smaller cell, which holds the nearer evaluations,
// answers (B), on either side of the node and whichever cell is visited first.
TEST(Refine, ANodeOnASharedEdgeTakesTheSmallerCellsAnswer) {
  const RefineGrid grid{3, 2, 3};  // S = 8; coarse cells [0,8] and [8,16] along x
  std::map<Node, std::string> outcome{{{8, 0}, "A"},  {{16, 0}, "A"}, {{8, 8}, "A"},
                                      {{16, 8}, "A"}, {{0, 0}, "B"},  {{0, 8}, "B"}};
  // The left cell's refinement down to side 2 along its right edge, B at (8, 4) and (8, 6).
  for (const Node& c : std::vector<Node>{{4, 0},
                                         {0, 4},
                                         {4, 4},
                                         {8, 4},
                                         {4, 8},  // side 4
                                         {6, 4},
                                         {4, 6},
                                         {6, 6},
                                         {8, 6},
                                         {6, 8}})  // side 2
    outcome[c] = "B";
  const Prediction p = predict(grid, outcome, {}, {8, 5});
  EXPECT_EQ(p.from, Prediction::From::AgreeingCell);
  EXPECT_EQ(p.outcome, "B");
  EXPECT_EQ(p.side, 2);
  // Off the edge, inside the right cell, the coarse cell answers.
  const Prediction q = predict(grid, outcome, {}, {9, 5});
  EXPECT_EQ(q.outcome, "A");
  EXPECT_EQ(q.side, 8);
}

TEST(Refine, ACellWaitsForACornerStillRunningAndAgreeingCornersAreLeftAlone) {
  const RefineGrid grid{2, 2, 1};
  std::map<Node, std::string> outcome{{{0, 0}, "a"}, {{2, 0}, "a"}, {{0, 2}, "a"}};
  EXPECT_TRUE(refinement_needs(grid, outcome, {{2, 2}}).empty());
  outcome[{2, 2}] = "a";
  EXPECT_TRUE(refinement_needs(grid, outcome, {}).empty());
  outcome[{2, 2}] = "failed";  // a failed corner is an outcome too
  EXPECT_EQ(refinement_needs(grid, outcome, {}).size(), 5u);
  // Present but unfinished children are not asked for again.
  EXPECT_EQ(refinement_needs(grid, outcome, {{1, 0}, {1, 1}}).size(), 3u);
}

TEST(Refine, LatticeValuesAreTidyAndFoundAgain) {
  const std::vector<double> axis{-0.05, -0.04, -0.03};
  EXPECT_DOUBLE_EQ(lattice_value(axis, 2, 0), -0.05);
  EXPECT_DOUBLE_EQ(lattice_value(axis, 2, 2), -0.045);
  EXPECT_DOUBLE_EQ(lattice_value(axis, 2, 5), -0.0375);
  for (int i = 0; i <= 8; ++i) EXPECT_EQ(lattice_index(axis, 2, lattice_value(axis, 2, i)), i);
  EXPECT_EQ(lattice_index(axis, 2, -0.0371), -1);
}

}  // namespace
