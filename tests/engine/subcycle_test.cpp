// The fused sub-cycle of the cytosol (ConfinedOperator::subcycle, used by the
// `subcycled_cytosol` scheme of every preset): it equals the sub-steps written out one pass at a
// time (stencil, then the per-cell sink update); it conserves mass to round-off (the loss it
// reports is exactly what left); the reaction-diffusion balance is its fixed point at any
// sub-step; and within its step limit it keeps C non-negative.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cytosol_cell.hpp"

namespace amoeba {
namespace {

using cytosol_test::Cell;
using cytosol_test::kD;
using cytosol_test::largest_difference;

// The sub-steps one pass at a time: D L C by the operator, then the sink update per cell.
void reference_subcycle(const Grid& g, const ConfinedOperator& op, Field& C, double tau, int n,
                        const LinearSink* sink, Field* loss) {
  Field lap(g);
  if (sink) loss->fill(0);
  for (int j = 0; j < n; ++j) {
    lap.fill(0);
    op.add_apply(C, kD, lap);
    for (std::size_t i = 0; i < C.size(); ++i) {
      if (!sink) {
        C[i] += tau * lap[i];
        continue;
      }
      const double c_new = (C[i] + tau * (lap[i] + sink->source[i])) / (1.0 + tau * sink->rate[i]);
      const double lost = sink->rate[i] * c_new;
      C[i] += tau * (lap[i] + sink->source[i] - lost);
      (*loss)[i] += lost / n;
    }
  }
}

TEST(Subcycle, EqualsTheSubStepsTakenOnePassAtATime) {
  Cell cell;
  const double tau = 0.9 * cell.tau_limit();
  for (bool with_sink : {false, true}) {
    Field fused = cell.start(), reference = fused;
    Field loss_fused(cell.g), loss_reference(cell.g);
    const LinearSink* sink = with_sink ? &cell.sink : nullptr;
    cell.op.subcycle(fused, kD, tau, 7, sink ? &sink->rate : nullptr,
                     sink ? &sink->source : nullptr, sink ? &loss_fused : nullptr);
    reference_subcycle(cell.g, cell.op, reference, tau, 7, sink, &loss_reference);
    // Only the sink's division (by 1 + tau rate, now a product with its reciprocal) and the
    // averaging of the loss are rounded differently.
    EXPECT_LT(largest_difference(fused, reference), 1e-13 * reference.max()) << with_sink;
    if (with_sink)
      EXPECT_LT(largest_difference(loss_fused, loss_reference), 1e-13 * loss_reference.max());
    else
      EXPECT_EQ(largest_difference(fused, reference), 0.0) << "no sink: the same arithmetic";
  }
}

TEST(Subcycle, MassThatLeavesIsExactlyTheReportedLoss) {
  Cell cell;
  const double tau = 0.9 * cell.tau_limit();
  const int n = 12;
  Field C = cell.start(), loss(cell.g);
  const double before = C.sum();
  double supplied = 0;
  for (std::size_t i = 0; i < C.size(); ++i) supplied += cell.sink.source[i];
  cell.op.subcycle(C, kD, tau, n, &cell.sink.rate, &cell.sink.source, &loss);
  // Sum over sub-steps of tau (source - lost) = n tau (sum source - mean loss).
  const double expected = before + n * tau * (supplied - loss.sum());
  EXPECT_NEAR(C.sum() / expected, 1.0, 1e-13);
  EXPECT_GT(loss.sum(), 0.0);
  Field plain = cell.start();
  cell.op.subcycle(plain, kD, tau, n, nullptr, nullptr, nullptr);
  EXPECT_NEAR(plain.sum() / before, 1.0, 1e-14) << "diffusion alone moves mass between cells";
}

TEST(Subcycle, TheReactionDiffusionBalanceIsItsFixedPoint) {
  Cell cell;
  // Relaxed at the largest sub-step (280 s: far beyond the slowest mode, diffusion across the
  // cell in ~3 s), the state satisfies the balance source - rate C + D L C = 0 ...
  Field C = cell.start(), loss(cell.g);
  cell.op.subcycle(C, kD, 0.9 * cell.tau_limit(), 20000, &cell.sink.rate, &cell.sink.source, &loss);
  Field residual(cell.g);
  cell.op.add_apply(C, kD, residual);
  double worst = 0;
  for (std::size_t i = 0; i < C.size(); ++i)
    worst = std::max(worst, std::abs(residual[i] + cell.sink.source[i] - cell.sink.rate[i] * C[i]));
  EXPECT_LT(worst, 1e-12 * cell.sink.source.max());
  // ... and a sub-cycle of another length keeps it: the balance, not the step, is the fixed
  // point (the patch side holds far less inhibitor than the other: the balance is a real one).
  const Field steady = C;
  cell.op.subcycle(C, kD, 0.3 * cell.tau_limit(), 100, &cell.sink.rate, &cell.sink.source, &loss);
  EXPECT_LT(largest_difference(C, steady), 1e-12 * steady.max());
  EXPECT_LT(steady.at(26, 16), 0.5 * steady.at(5, 16));
}

TEST(Subcycle, WithinItsLimitTheConcentrationStaysNonNegative) {
  Cell cell;
  Field C(cell.g), loss(cell.g);
  C.at(16, 16) = 1.0;  // a spike: the sharpest thing a sub-step can meet
  cell.op.subcycle(C, kD, 0.9 * cell.tau_limit(), 50, &cell.sink.rate, &cell.sink.source, &loss);
  EXPECT_GE(C.min(), 0.0);
}

}  // namespace
}  // namespace amoeba
