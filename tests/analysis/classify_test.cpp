// The five motility classes on synthetic run files with known answers, through analyze_run
// (the real reader, every per-snapshot measurement and the classifier).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analysis/analyze.hpp"
#include "analysis/synthetic_run.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::Box;
using synthetic::Cell;
using synthetic::Frame;
using synthetic::kPi;

const Box kBox{30, 48};
constexpr double kSnapshotEvery = 10;  // s
constexpr double kDuration = 1200;     // s: a 200 s transient before the default window

using synthetic::Program;

std::vector<Frame> run_program(const Program& p, Vec2 start, bool co_moving) {
  return synthetic::run_program(p, start, co_moving, kBox, kSnapshotEvery, kDuration);
}

AnalysisResult analyse(const std::string& name, const Cell& cell, const std::vector<Frame>& frames,
                       const synthetic::FlowField& flow = {}) {
  const std::string path = synthetic::temp_path(name);
  synthetic::write_run(path, kBox, cell, frames, "finished", flow);
  return analyze_run(path);
}

TEST(Classify, StraightRunIsPersistentRunner) {
  const double heading = 0.5, speed = 0.1, spin = 0.004;
  const Program p{
      [&](double) { return Vec2(speed * std::cos(heading), speed * std::sin(heading)); },
      [&](double) { return heading; }, [](double) { return 1.0; }};
  // The flow: the cell velocity plus a rigid spin, so the co-moving speed is spin * r.
  const synthetic::FlowField flow = [&](const Frame&, const Vec2& d) -> Vec2 {
    return Vec2(speed * std::cos(heading) - spin * d.y(), speed * std::sin(heading) + spin * d.x());
  };
  // Fixed box: the cell crosses it four times.
  const AnalysisResult r = analyse("persistent", {4, 1.6, 2}, run_program(p, {5, 5}, false), flow);
  EXPECT_EQ(r.classification.motility_class, "persistent_runner");
  EXPECT_GT(r.classification.margin, 0.05);
  EXPECT_NEAR(r.metrics.mean_speed, speed, 0.01 * speed);
  EXPECT_NEAR(r.metrics.net_displacement, speed * 1000, 0.01 * speed * 1000);
  EXPECT_NEAR(r.metrics.straightness, 1, 1e-3);
  EXPECT_NEAR(r.metrics.mean_elongation, std::log2(1.6), 0.02);
  EXPECT_EQ(r.rd.kind, "polarisation");
  EXPECT_EQ(r.shape, "oval");
  EXPECT_DOUBLE_EQ(r.t0, 200);
  EXPECT_DOUBLE_EQ(r.t1, 1200);
  ASSERT_TRUE(r.metrics.cortical_flow && r.metrics.cytosolic_flow);
  // Contour of the ellipse: mean radius ~ 4; cytosol: mean r over the ellipse ~ 2/3 of that.
  EXPECT_NEAR(*r.metrics.cortical_flow, spin * 4.1, 0.1 * spin * 4);
  EXPECT_NEAR(*r.metrics.cytosolic_flow, spin * 4.1 * 2 / 3, 0.1 * spin * 4 * 2 / 3);
}

TEST(Classify, CircleIsCircularRunnerWithPeriodWithin2Percent) {
  const double radius = 10, period = 400, omega = 2 * kPi / period;
  const Program p{[&](double t) {
                    return Vec2(-radius * omega * std::sin(omega * t),
                                radius * omega * std::cos(omega * t));
                  },
                  [&](double t) { return omega * t + kPi / 2; },  // patch at the front
                  [](double) { return 1.0; }};
  const AnalysisResult r = analyse("circular", {4, 1.3, 2}, run_program(p, {radius, 0}, true));
  EXPECT_EQ(r.classification.motility_class, "circular_runner");
  EXPECT_GT(r.classification.margin, 0.05);
  const double circle_period = 2 * kPi / std::abs(r.motility.turning.mean_rate);
  EXPECT_NEAR(circle_period, period, 0.02 * period);
  EXPECT_EQ(r.rd.kind, "rotation");
  ASSERT_TRUE(r.rd.period.has_value());
  EXPECT_NEAR(*r.rd.period, period, 0.02 * period);
  const Vacf& c = r.motility.vacf;
  for (std::size_t j = 0; j < c.values.size(); ++j)
    EXPECT_NEAR(c.values[j], std::cos(omega * c.lag_step * j), 0.03) << "lag " << j;
  EXPECT_NEAR(r.metrics.mean_speed, radius * omega, 0.02 * radius * omega);
}

TEST(Classify, ZigZagReversalsWithPolarityDipsAreAlternatingRunner) {
  const double half = 100, speed = 0.15, heading = 0.3;
  // The patch reappears roughly opposite each time, a little off (staggered motion).
  const std::vector<double> stagger{0.3,  -0.2, 0.35,  -0.3, 0.1,  -0.35, 0.25,
                                    -0.1, 0.3,  -0.25, 0.2,  -0.3, 0.15};
  auto direction = [&](double t) {
    const int k = static_cast<int>(std::floor(t / half));
    return heading + (k % 2 ? kPi : 0.0) + stagger[static_cast<std::size_t>(k) % stagger.size()];
  };
  auto strength = [&](double t) { return std::abs(std::sin(kPi * t / half)); };
  const Program p{[&](double t) -> Vec2 {
                    return Vec2(std::cos(direction(t)), std::sin(direction(t))) * speed *
                           strength(t);
                  },
                  direction, strength};
  const AnalysisResult r = analyse("alternating", {4, 1.2, 2}, run_program(p, {15, 15}, true));
  EXPECT_EQ(r.classification.motility_class, "alternating_runner");
  EXPECT_GT(r.classification.margin, 0.05);
  EXPECT_EQ(r.rd.kind, "oscillation");
  ASSERT_TRUE(r.rd.period.has_value());
  EXPECT_NEAR(*r.rd.period, 2 * half, 0.02 * 2 * half);
  EXPECT_GE(r.rd.features.reversals, 9);
  EXPECT_LT(r.rd.features.dip_ratio, 0.5);
}

// An oscillating RD pattern pushes the cell to and fro along one axis (the paper's cell I is
// such a cell), a stroke of 6 um for a cell of radius 4 um. The cell of one snapshot does not
// hold the far end of the stroke (the literal reading fails), but every point of the path lies
// inside the cell for more than half the time, so the run is stationary (version 6). The same
// shuttle with a 16 um stroke leaves its footprint (each end covered a third of the time) and
// is an alternating runner.
TEST(Classify, AShuttleInsideItsFootprintIsStationaryAndALongerOneAlternates) {
  const double half = 100, heading = 0.3;
  auto direction = [&](double t) {
    return heading + (static_cast<int>(std::floor(t / half)) % 2 ? kPi : 0.0);
  };
  auto strength = [&](double t) { return std::abs(std::sin(kPi * t / half)); };
  auto shuttle = [&](double stroke) {
    const double speed = stroke * kPi / (2 * half);  // a leg of |sin| at this peak speed
    return Program{[=](double t) -> Vec2 {
                     return Vec2(std::cos(direction(t)), std::sin(direction(t))) * speed *
                            strength(t);
                   },
                   direction, strength};
  };
  const AnalysisResult short_stroke =
      analyse("shuttle_short", {4, 1, 2}, run_program(shuttle(6), {15, 15}, true));
  EXPECT_LT(short_stroke.motility.min_phi_on_trajectory, 0.5);  // the literal reading fails
  // Each end of a stroke 2A with A = 3 um is inside for acos(1 - R / A) / pi = 0.61 of the time.
  EXPECT_NEAR(short_stroke.motility.time_inside_min, std::acos(1 - 4.0 / 3) / kPi, 0.05);
  EXPECT_EQ(short_stroke.classification.motility_class, "stationary");
  EXPECT_EQ(short_stroke.rd.kind, "oscillation");
  Thresholds literal;  // the literal reading (versions 1-3 and 5) calls the same run alternating
  literal.stationary_literal = true;
  EXPECT_EQ(classify(short_stroke.motility, literal).motility_class, "alternating_runner");

  const AnalysisResult long_stroke =
      analyse("shuttle_long", {4, 1, 2}, run_program(shuttle(16), {15, 15}, true));
  EXPECT_NEAR(long_stroke.motility.time_inside_min, 1.0 / 3, 0.05);  // acos(1/2) / pi
  EXPECT_EQ(long_stroke.classification.motility_class, "alternating_runner");
}

TEST(Classify, RareTurnsAreRunAndTurn) {
  const double speed = 0.12, turn_time = 40;
  struct Turn {
    double start, angle;
  };
  const std::vector<Turn> turns{{180, 1.4}, {560, -1.75}, {1010, 1.2}};
  auto direction = [&](double t) {
    double theta = 0.2;
    for (const Turn& turn : turns)
      theta += turn.angle * std::clamp((t - turn.start) / turn_time, 0.0, 1.0);
    return theta;
  };
  // The patch spreads (|P| drops) and the cell slows while it turns.
  auto calm = [&](double t) {
    double s = 1;
    for (const Turn& turn : turns)
      if (t > turn.start && t < turn.start + turn_time) s = 0.3;
    return s;
  };
  const Program p{[&](double t) -> Vec2 {
                    return Vec2(std::cos(direction(t)), std::sin(direction(t))) * speed * calm(t);
                  },
                  direction, calm};
  const AnalysisResult r = analyse("run_and_turn", {4, 1.5, 2}, run_program(p, {15, 15}, true));
  EXPECT_EQ(r.classification.motility_class, "run_and_turn");
  EXPECT_GT(r.classification.margin, 0.05);
  EXPECT_EQ(r.rd.kind, "polarisation");
  EXPECT_LT(r.metrics.straightness, 0.9);
  EXPECT_GT(r.rd.features.static_fraction, 0.8);
}

TEST(Classify, JitterInsideTheCellIsStationary) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Frame> frames;
  for (double t = 0; t <= kDuration; t += kSnapshotEvery) {
    Vec2 jitter = Vec2::Zero();
    do jitter = Vec2(unit(rng), unit(rng));
    while (jitter.norm() > 1);
    Frame f;
    f.t = t;
    f.centre = Vec2(29, 15) + 1.5 * jitter;  // across the box edge
    f.patch_angle = 2 * kPi * t / 150;       // a rotating patch
    frames.push_back(f);
  }
  const AnalysisResult r = analyse("stationary", {4, 1, 2}, frames);
  EXPECT_EQ(r.classification.motility_class, "stationary");
  EXPECT_GT(r.classification.margin, 0.5);
  EXPECT_GT(r.motility.min_phi_on_trajectory, 0.9);
  EXPECT_EQ(r.shape, "circular");
  EXPECT_EQ(r.rd.kind, "rotation");
  ASSERT_TRUE(r.rd.period.has_value());
  EXPECT_NEAR(*r.rd.period, 150, 3);
}

// A wandering cell (heading diffusing, not turning steadily) with a patch that rotates
// steadily: no rule holds, so the run is undetermined, with the closest rule kept as its
// nearest class and a negative margin.
TEST(Classify, NoRuleHoldingIsUndeterminedWithItsNearestClass) {
  std::mt19937 rng(11);
  std::normal_distribution<double> kick(0, 0.25);
  double heading = 0;
  std::vector<double> headings;
  for (double t = 0; t <= kDuration + 1; t += 0.5) {
    headings.push_back(heading);
    heading += kick(rng) * std::sqrt(0.5 / 10);
  }
  const double speed = 0.05;
  auto head = [&](double t) {
    return headings[std::min(headings.size() - 1, std::size_t(t / 0.5))];
  };
  const Program p{
      [&](double t) { return Vec2(speed * std::cos(head(t)), speed * std::sin(head(t))); },
      [&](double t) { return 2 * kPi * t / 150; }, [](double) { return 1.0; }};
  const AnalysisResult r = analyse("undetermined", {4, 1.3, 2}, run_program(p, {5, 5}, false));
  EXPECT_EQ(r.classification.motility_class, "undetermined");
  EXPECT_FALSE(r.classification.matched);
  EXPECT_LT(r.classification.margin, 0);
  EXPECT_NE(r.classification.nearest_class, "undetermined");
  EXPECT_FALSE(r.classification.nearest_class.empty());
  const auto j = r.to_json();
  EXPECT_EQ(j["motility_class"], "undetermined");
  EXPECT_EQ(j["nearest_class"], r.classification.nearest_class);
  EXPECT_EQ(j["features"]["rule_matched"], false);
}

TEST(Classify, WindowOptionSelectsTheTail) {
  std::vector<Frame> frames;
  for (double t = 0; t <= 300; t += kSnapshotEvery) {
    Frame f;
    f.t = t;
    f.centre = Vec2(15, 15);
    frames.push_back(f);
  }
  const std::string path = synthetic::temp_path("window");
  synthetic::write_run(path, kBox, {4, 1, 2}, frames);
  EXPECT_DOUBLE_EQ(analyze_run(path).t0, 0);  // shorter than the default window: whole run
  Thresholds th;
  th.window = 100;
  const AnalysisResult r = analyze_run(path, th);
  EXPECT_DOUBLE_EQ(r.t0, 200);
  EXPECT_EQ(r.samples, 11u);
}

}  // namespace
}  // namespace amoeba::analysis
