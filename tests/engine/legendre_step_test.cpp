// The cytosol's RKL2 super-step (core/legendre_stages.hpp, ConfinedOperator::legendre_step, the
// `legendre_cytosol` diffusion scheme): its stage polynomial is bounded by one on the whole
// interval it claims and agrees with exp(z) to second order; the fused step equals the stages
// written out one at a time (2 to 7 stages, with and without the sink); on a cell with a sink it
// conserves mass to round-off (the loss it reports is exactly what left), keeps the
// reaction-diffusion balance at any dt, converges at second order in dt to the solution the
// sub-cycle converges to, and stays bounded at a step a hundred times the explicit limit; on the
// shipped motile scene at the stability limit it conserves both pools and runs the cell where
// the sub-cycle does.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "core/legendre_stages.hpp"
#include "cytosol_cell.hpp"
#include "motile_fixture.hpp"

namespace amoeba {
namespace {

using cytosol_test::Cell;
using cytosol_test::kD;
using cytosol_test::largest_difference;

// The stage recurrence on y' = lambda y with dt = 1: R(z), z = lambda.
double amplification(const LegendreStages& st, double z) {
  const double y0 = 1.0, m0 = z * y0;
  double y2 = y0, y1 = y0 + st.mu_tilde[1] * m0;
  for (int j = 2; j <= st.s; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const double y = st.mu[k] * y1 + st.nu[k] * y2 + (1 - st.mu[k] - st.nu[k]) * y0 +
                     st.mu_tilde[k] * z * y1 + st.gamma_tilde[k] * m0;
    y2 = y1;
    y1 = y;
  }
  return y1;
}

TEST(LegendreStages, BoundedByOneOnTheWholeIntervalTheyClaim) {
  for (int s = 2; s <= 40; ++s) {
    const LegendreStages st = legendre_stages(s);
    const double end = -(s * s + s - 2) / 2.0;
    double worst = 0;
    for (int i = 0; i <= 4000; ++i)
      worst = std::max(worst, std::abs(amplification(st, end * i / 4000.0)));
    EXPECT_LE(worst, 1 + 1e-12) << s << " stages";
    // Beyond the interval the polynomial grows: the claim is not loose by a large factor.
    EXPECT_GT(std::abs(amplification(st, 1.3 * end)), 1.0) << s << " stages";
  }
}

TEST(LegendreStages, TheStageCountIsTheSmallestThatCoversTheStep) {
  for (double r : {0.0, 0.5, 1.0, 1.01, 7.0, 26.0, 100.0, 1234.5}) {
    const int s = legendre_stage_count(r);
    EXPECT_GE(s * s + s - 2, 4 * r) << r;
    if (s > 2) {
      EXPECT_LT((s - 1) * (s - 1) + (s - 1) - 2, 4 * r) << r;
    }
  }
}

TEST(LegendreStages, AgreeWithTheExponentialToSecondOrder) {
  for (int s : {2, 5, 12, 30}) {
    const LegendreStages st = legendre_stages(s);
    // Local error z^3 / 6 - ...: halving z divides it by about 8.
    const double e1 = std::abs(amplification(st, -0.02) - std::exp(-0.02));
    const double e2 = std::abs(amplification(st, -0.01) - std::exp(-0.01));
    EXPECT_GT(std::log2(e1 / e2), 2.8) << s << " stages";
    EXPECT_LT(std::log2(e1 / e2), 3.2) << s << " stages";
  }
}

// The stages the diffusion effect takes for dt (its safety 0.9).
LegendreStages stages_for(const Cell& cell, double dt) {
  return legendre_stages(cell.op.legendre_stage_count_for(kD, dt, &cell.sink.rate, 0.9));
}

// The stages written out one at a time, each a full field: M(Y) = D L Y + source - rate Y by
// the operator, then the recurrence, the loss by its own recurrence.
void reference_stages(const Cell& cell, Field& C, double dt, const LegendreStages& st, bool sink,
                      Field& loss) {
  const Grid& g = cell.g;
  auto M = [&](const Field& Y) {
    Field m(g);
    cell.op.add_apply(Y, kD, m);
    if (sink)
      for (std::size_t i = 0; i < m.size(); ++i)
        m[i] += cell.sink.source[i] - cell.sink.rate[i] * Y[i];
    return m;
  };
  auto lost = [&](const Field& Y) {
    Field l(g);
    if (sink)
      for (std::size_t i = 0; i < l.size(); ++i) l[i] = cell.sink.rate[i] * Y[i];
    return l;
  };
  const Field y0 = C, m0 = M(y0), l0rate = lost(y0);
  std::vector<Field> y{y0, y0}, l{Field(g), Field(g)};
  for (std::size_t i = 0; i < C.size(); ++i) {
    y[1][i] = y0[i] + st.mu_tilde[1] * dt * m0[i];
    l[1][i] = st.mu_tilde[1] * dt * l0rate[i];
  }
  for (int j = 2; j <= st.s; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const Field m = M(y[k - 1]), r = lost(y[k - 1]);
    Field yj(g), lj(g);
    for (std::size_t i = 0; i < C.size(); ++i) {
      yj[i] = st.mu[k] * y[k - 1][i] + st.nu[k] * y[k - 2][i] + (1 - st.mu[k] - st.nu[k]) * y0[i] +
              st.mu_tilde[k] * dt * m[i] + st.gamma_tilde[k] * dt * m0[i];
      lj[i] = st.mu[k] * l[k - 1][i] + st.nu[k] * l[k - 2][i] + st.mu_tilde[k] * dt * r[i] +
              st.gamma_tilde[k] * dt * l0rate[i];
    }
    y.push_back(yj);
    l.push_back(lj);
  }
  C = y.back();
  for (std::size_t i = 0; i < C.size(); ++i) loss[i] = l.back()[i] / dt;
}

TEST(LegendreStep, EqualsTheStagesTakenOneAtATime) {
  Cell cell;
  const double dt = 3 * cell.tau_limit();
  for (int s = 2; s <= 7; ++s)
    for (bool sink : {false, true}) {
      const LegendreStages st = legendre_stages(s);
      Field fused = cell.start(), reference = fused, loss_fused(cell.g), loss_reference(cell.g);
      cell.op.legendre_step(fused, kD, dt, st, sink ? &cell.sink.rate : nullptr,
                            sink ? &cell.sink.source : nullptr, sink ? &loss_fused : nullptr);
      reference_stages(cell, reference, dt, st, sink, loss_reference);
      // The fused pass takes the stencil from q = Y / w of the previous stage, as add_apply
      // does: the same arithmetic.
      EXPECT_LT(largest_difference(fused, reference), 1e-14 * reference.max())
          << s << " stages, sink " << sink;
      if (sink) {
        EXPECT_LT(largest_difference(loss_fused, loss_reference), 1e-13 * loss_reference.max())
            << s << " stages";
      }
    }
}

TEST(LegendreStep, MassThatLeavesIsExactlyTheReportedLoss) {
  Cell cell;
  const double dt = 20 * cell.tau_limit();
  Field C = cell.start(), loss(cell.g);
  const double before = C.sum();
  const LegendreStages st = stages_for(cell, dt);
  cell.op.legendre_step(C, kD, dt, st, &cell.sink.rate, &cell.sink.source, &loss);
  const double expected = before + dt * (cell.sink.source.sum() - loss.sum());
  EXPECT_NEAR(C.sum() / expected, 1.0, 1e-13);
  EXPECT_GT(loss.sum(), 0.0);
  Field plain = cell.start();
  cell.op.legendre_step(plain, kD, dt, st, nullptr, nullptr, nullptr);
  EXPECT_NEAR(plain.sum() / before, 1.0, 1e-14) << "diffusion alone moves mass between cells";
}

TEST(LegendreStep, TheReactionDiffusionBalanceIsItsFixedPointAtAnyStep) {
  Cell cell;
  // The balance, relaxed by the sub-cycle (its own fixed point; subcycle_test.cpp).
  Field C = cell.start(), loss(cell.g);
  cell.op.subcycle(C, kD, 0.9 * cell.tau_limit(), 20000, &cell.sink.rate, &cell.sink.source, &loss);
  const Field steady = C;
  for (double dt : {0.3 * cell.tau_limit(), 0.05, 2.0}) {
    C = steady;
    const LegendreStages st = stages_for(cell, dt);
    cell.op.legendre_step(C, kD, dt, st, &cell.sink.rate, &cell.sink.source, &loss);
    EXPECT_LT(largest_difference(C, steady), 1e-11 * steady.max()) << dt << " s, " << st.s;
    // What the balance loses per second is rate * C, whatever the step.
    double worst = 0;
    for (std::size_t i = 0; i < C.size(); ++i)
      worst = std::max(worst, std::abs(loss[i] - cell.sink.rate[i] * steady[i]));
    EXPECT_LT(worst, 1e-11 * cell.sink.source.max() * 10) << dt << " s";
  }
}

TEST(LegendreStep, ConvergesAtSecondOrderToTheSubCyclesLimit) {
  Cell cell;
  const double T = 0.08;  // about 7 explicit limits of the diffusion: the super-stepping regime
  // Fixed stages (enough for the largest dt) so that only dt changes.
  const LegendreStages st = stages_for(cell, T / 4);
  auto run = [&](int steps) {
    Field C = cell.start(), loss(cell.g);
    for (int i = 0; i < steps; ++i)
      cell.op.legendre_step(C, kD, T / steps, st, &cell.sink.rate, &cell.sink.source, &loss);
    return C;
  };
  const Field reference = run(2048);
  std::vector<double> errors;
  for (int steps : {4, 8, 16, 32, 64, 128})
    errors.push_back(largest_difference(run(steps), reference));
  for (std::size_t i = 0; i + 1 < errors.size(); ++i)
    EXPECT_GT(std::log2(errors[i] / errors[i + 1]), 1.8)
        << (4 << i) << " steps: " << errors[i] << ", then " << errors[i + 1];
  // The limit is the equation's solution: the first-order sub-cycle approaches it as tau -> 0.
  Field fine = cell.start(), loss(cell.g);
  const int n = 40000;
  cell.op.subcycle(fine, kD, T / n, n, &cell.sink.rate, &cell.sink.source, &loss);
  EXPECT_LT(largest_difference(fine, reference), 1e-5 * reference.max());
}

// What the method does not do, pinned so that it is not forgotten: a stiff sink's transient
// (rate dt = 20 here; the inhibitor's k2 a reaches 900 /s, dt 0.05 s gives 45) is damped per
// step only by the stage polynomial, which stays between 0 and 1 there, where the exact
// solution decays by exp(-20) and the sub-cycle's implicit sink by (1 + 20 / n)^-n: two such
// steps leave a third of the start's deviation. Second order holds once rate dt is a few units
// (the test above: largest errors 0.18, 0.032, 2.8e-4, 6.5e-5, 1.6e-5, 3.9e-6 at rate dt 10 down
// to 0.31, against a maximum of 1.45).
TEST(LegendreStep, DampsAStiffSinksTransientOnlyWeakly) {
  Cell cell;
  const double T = 0.08;
  const LegendreStages st = stages_for(cell, T / 2);
  Field C = cell.start(), loss(cell.g);
  for (int i = 0; i < 2; ++i)
    cell.op.legendre_step(C, kD, T / 2, st, &cell.sink.rate, &cell.sink.source, &loss);
  Field exact = cell.start();
  const int n = 40000;
  cell.op.subcycle(exact, kD, T / n, n, &cell.sink.rate, &cell.sink.source, &loss);
  // Measured: 0.21 of the maximum left of the start's 0.65.
  const double left = largest_difference(C, exact), start = largest_difference(cell.start(), exact);
  EXPECT_GT(left, 0.2 * start);
  EXPECT_LT(left, start);
}

TEST(LegendreStep, BoundedAtAStepAHundredTimesTheExplicitLimit) {
  Cell cell;
  Field C(cell.g), loss(cell.g);
  C.at(16, 16) = 1.0;  // a spike: the sharpest thing a stage can meet
  const double dt = 100 * cell.tau_limit();
  cell.op.legendre_step(C, kD, dt, stages_for(cell, dt), &cell.sink.rate, &cell.sink.source, &loss);
  EXPECT_LE(C.max_abs(), 1.0);
  EXPECT_GT(C.sum(), 0.0);
}

// The shipped motile scene (rotation start, kC 0.04) with the cytosol scheme and tolerance
// given: at tolerance 0.5 dt sits at the stability limit of the cortical diffusion, 0.05 s,
// where the super-step takes about 12 stages a species.
Scene shipped_runner(const std::string& scheme, double tolerance) {
  const std::string dir = std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes";
  nlohmann::json j = nlohmann::json::parse(std::ifstream(dir + "/motile.json"));
  j["initial"] = {{"profile", "rotation"}};
  j["time"]["tolerance"] = tolerance;
  j["effects"]["diffusion"] = {{"scheme", scheme}};
  return load_scene(j, dir);
}

std::array<double, 2> pools(const State& s) {
  return {integral(s.C[kSubstrate], s.grid) + integral(s.C[kActivator], s.grid) +
              integral(s.C[kComplex], s.grid),
          integral(s.C[kInhibitor], s.grid) + integral(s.C[kComplex], s.grid)};
}

TEST(LegendreCytosol, OnAMovingCellConservesBothPoolsAndAgreesWithTheSubCycle) {
  Simulation legendre(shipped_runner("legendre_cytosol", 0.5));
  Simulation subcycled(shipped_runner("subcycled_cytosol", 0.5));
  const auto before = pools(legendre.state());
  const double end = 100.0;
  test::run_until(legendre, end);
  test::run_until(subcycled, end);
  const State &s = legendre.state(), &r = subcycled.state();
  const auto after = pools(s);
  EXPECT_NEAR(after[0] / before[0], 1.0, 1e-12);
  EXPECT_NEAR(after[1] / before[1], 1.0, 1e-12);
  const auto stats = legendre.effect_stats()["diffusion"];
  EXPECT_GT(stats["stages_per_step"].get<double>(), 8.0) << "dt at the stability limit";
  EXPECT_LT(stats["clipped_fraction_max"].get<double>(), 1e-9);
  // The cell has run (the co-moving origin moved with it) and both schemes put it in the same
  // place: the cytosol's scheme is not what sets the runner.
  const double moved = std::hypot(s.origin[0], s.origin[1]);
  EXPECT_GT(moved, 10.0);
  // Measured: the same co-moving shifts after 27 um, the interface (phi) 1.4e-3 apart, the fields
  // 2e-3 (a) and 5e-3 (in) of their maxima apart (the two differ in how they damp the inhibitor's
  // stiff sink: DampsAStiffSinksTransientOnlyWeakly).
  EXPECT_EQ(s.origin[0], r.origin[0]);
  EXPECT_EQ(s.origin[1], r.origin[1]);
  EXPECT_LT(largest_difference(s.phi, r.phi), 1e-2) << largest_difference(s.phi, r.phi);
  EXPECT_LT(largest_difference(s.C[kActivator], r.C[kActivator]), 1e-2 * r.C[kActivator].max());
  EXPECT_LT(largest_difference(s.C[kInhibitor], r.C[kInhibitor]), 1e-2 * r.C[kInhibitor].max());
}

}  // namespace
}  // namespace amoeba
