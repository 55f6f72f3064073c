// Early stop and extension (analysis/run_length.hpp): the rule on hand-made looks, and the
// whole loop a sweep task runs (analyse at each look time, judge) on synthetic run files read by
// the real analysis: a settled persistent runner stops early; a cell that starts turning after
// 600 s is not stopped before it, and ends with the class the full run has.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analyze.hpp"
#include "analysis/run_length.hpp"
#include "synthetic_run.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::Frame;
using synthetic::kPi;

Look look(double t, const std::string& cls, double margin, const std::string& rd = "polarisation",
          std::optional<double> period = std::nullopt) {
  Look l;
  l.t = t;
  l.matched = cls != "undetermined";
  l.motility_class = cls;
  l.margin = margin;
  l.rd_pattern = rd;
  l.rd_period = period;
  return l;
}

// Looks every 100 s with the same class, up to `until`.
std::vector<Look> steady(double until, const std::string& cls, double margin,
                         const std::string& rd = "polarisation",
                         std::optional<double> period = std::nullopt) {
  std::vector<Look> looks;
  for (double t = 100; t <= until + 1e-9; t += 100)
    looks.push_back(look(t, cls, margin, rd, period));
  return looks;
}

TEST(RunLength, StaticPatchSettlesAfterPeriodsTimesThePersistenceTime) {
  const RunLengthPolicy p;                                          // 2 x 300 s
  EXPECT_FALSE(settled(steady(600, "persistent_runner", 0.1), p));  // held 500 s
  EXPECT_TRUE(settled(steady(700, "persistent_runner", 0.1), p));   // held 600 s
  const Verdict v = judge(steady(700, "persistent_runner", 0.1), p, 1000);
  EXPECT_EQ(v.ended_by, kEndedSettled);
  EXPECT_DOUBLE_EQ(v.next, 700);
  const Verdict go = judge(steady(600, "persistent_runner", 0.1), p, 1000);
  EXPECT_EQ(go.ended_by, "");
  EXPECT_DOUBLE_EQ(go.next, 700);
}

TEST(RunLength, PeriodicPatternSettlesAfterPeriodsRdPeriods) {
  const RunLengthPolicy p;
  // Oscillation with a 90 s period: 2 periods = 180 s, so looks 100 s apart need 200 s.
  auto looks = steady(200, "stationary", 1.0, "oscillation", 90.0);
  EXPECT_FALSE(settled(looks, p));
  looks.push_back(look(300, "stationary", 1.0, "oscillation", 90.0));
  EXPECT_TRUE(settled(looks, p));
  // A 400 s rotation needs 800 s: a circular runner of a 1000 s run is not cut.
  auto circular = steady(900, "circular_runner", 0.8, "rotation", 400.0);
  EXPECT_TRUE(settled(circular, p));
  circular.erase(circular.begin());  // from 200 s: held only 700 s
  EXPECT_FALSE(settled(circular, p));
}

TEST(RunLength, AnyChangeInTheSpanRestartsIt) {
  const RunLengthPolicy p;
  auto looks = steady(900, "persistent_runner", 0.1);
  looks[3] = look(400, "run_and_turn", 0.2);  // another class at 400 s
  EXPECT_FALSE(settled(looks, p));
  looks = steady(900, "persistent_runner", 0.1);
  looks[3].rd_pattern = "none";  // the same class over another RD pattern
  EXPECT_FALSE(settled(looks, p));
  looks = steady(900, "persistent_runner", 0.1);
  looks[3].margin = 0.04;  // too close to the rule's edge at one look
  EXPECT_FALSE(settled(looks, p));
  looks = steady(900, "stationary", 1.0);
  looks.back().margin = 0.75;  // fallen by a quarter: the cell is leaving its rule
  EXPECT_FALSE(settled(looks, p));
  looks.back().margin = 0.85;  // within max_margin_drop (a fifth)
  EXPECT_TRUE(settled(looks, p));
  EXPECT_FALSE(settled(steady(900, "undetermined", -0.2), p));
}

TEST(RunLength, UndeterminedAtTheEndIsExtendedUpToTheCap) {
  RunLengthPolicy p;
  auto looks = steady(1000, "undetermined", -0.1);
  EXPECT_EQ(judge(looks, p, 1000).ended_by, kEndedAtEnd);  // extend_to 0: never extended
  p.extend_to = 1250;
  Verdict v = judge(looks, p, 1000);
  EXPECT_EQ(v.ended_by, "");
  EXPECT_DOUBLE_EQ(v.next, 1100);
  looks.push_back(look(1100, "undetermined", -0.05));
  looks.push_back(look(1200, "undetermined", -0.05));
  EXPECT_DOUBLE_EQ(judge(looks, p, 1000).next, 1250);  // never past the cap
  looks.push_back(look(1250, "undetermined", -0.01));
  EXPECT_EQ(judge(looks, p, 1000).ended_by, kEndedAtCap);
  looks.back() = look(1250, "alternating_runner", 0.02);
  EXPECT_EQ(judge(looks, p, 1000).ended_by, kEndedExtended);
  // A determined class at the end is the answer, whatever the extension allows.
  EXPECT_EQ(judge(steady(1000, "run_and_turn", 0.01), p, 1000).ended_by, kEndedAtEnd);
  // Look times: multiples of the interval, never past the end.
  EXPECT_DOUBLE_EQ(judge(steady(900, "undetermined", -0.1), p, 950).next, 950);
}

// The sweep task's loop over one synthetic run file: analyse up to each look time (what the
// run file holds then), judge; returns the look it stopped at and why.
std::pair<Look, std::string> run_with_early_stop(const std::string& path, double end,
                                                 const RunLengthPolicy& p) {
  std::vector<Look> looks;
  double t = p.check_interval;
  for (;;) {
    Thresholds th;
    th.until = t;
    looks.push_back(look_of(analyze_run(path, th).to_json()));
    const Verdict v = judge(looks, p, end);
    if (!v.ended_by.empty()) return {looks.back(), v.ended_by};
    t = v.next;
  }
}

const synthetic::Box kBox{30, 48};

std::string straight_then_turns(const std::string& name,
                                std::vector<std::pair<double, double>> turns) {
  const double speed = 0.12, turn_time = 40;
  auto direction = [=](double t) {
    double theta = 0.2;
    for (const auto& [start, angle] : turns)
      theta += angle * std::clamp((t - start) / turn_time, 0.0, 1.0);
    return theta;
  };
  auto calm = [=](double t) {  // the patch spreads and the cell slows while it turns
    for (const auto& [start, angle] : turns)
      if (t > start && t < start + turn_time) return 0.3;
    return 1.0;
  };
  const synthetic::Program program{[=](double t) -> Vec2 {
                                     return Vec2(std::cos(direction(t)), std::sin(direction(t))) *
                                            speed * calm(t);
                                   },
                                   direction, calm};
  const std::string path = synthetic::temp_path(name);
  synthetic::write_run(path, kBox, {4, 1.5, 2},
                       synthetic::run_program(program, {15, 15}, true, kBox, 10, 1000));
  return path;
}

TEST(RunLength, SettledPersistentRunStopsEarlyWithItsFullLengthClass) {
  const std::string path = straight_then_turns("settled", {});
  const AnalysisResult full = analyze_run(path);
  ASSERT_EQ(full.classification.motility_class, "persistent_runner");
  const auto [stop, why] = run_with_early_stop(path, 1000, RunLengthPolicy{});
  EXPECT_EQ(why, kEndedSettled);
  EXPECT_DOUBLE_EQ(stop.t, 700);  // 2 x 300 s of the same class after the first look
  EXPECT_EQ(stop.motility_class, full.classification.motility_class);
}

TEST(RunLength, RunAndTurnCellTurningAfter600sIsNotStoppedBeforeIt) {
  const std::string path = straight_then_turns("late_turn", {{620, 1.4}, {850, -1.75}});
  const AnalysisResult full = analyze_run(path);
  ASSERT_EQ(full.classification.motility_class, "run_and_turn");
  // Before the turn it is a persistent runner, by the same rules.
  Thresholds th;
  th.until = 600;
  ASSERT_EQ(analyze_run(path, th).classification.motility_class, "persistent_runner");
  const auto [stop, why] = run_with_early_stop(path, 1000, RunLengthPolicy{});
  EXPECT_GT(stop.t, 620);
  EXPECT_EQ(stop.motility_class, "run_and_turn");
  EXPECT_EQ(why, kEndedAtEnd);
  // What keeps it going at 700 s is the falling margin: still a persistent runner over
  // [0, 700] s, its straightness already down from ~1 toward the rule's 0.9.
  RunLengthPolicy blind;
  blind.max_margin_drop = 1;
  const auto [wrong, how] = run_with_early_stop(path, 1000, blind);
  EXPECT_EQ(how, kEndedSettled);
  EXPECT_DOUBLE_EQ(wrong.t, 700);
  EXPECT_EQ(wrong.motility_class, "persistent_runner");
}

TEST(RunLength, LookRoundTripsThroughJson) {
  const Look a = look(300, "stationary", 0.97, "oscillation", 88.5);
  const Look b = look_from_json(to_json(a));
  EXPECT_EQ(b.t, a.t);
  EXPECT_EQ(b.motility_class, a.motility_class);
  EXPECT_EQ(b.matched, a.matched);
  EXPECT_EQ(b.margin, a.margin);
  EXPECT_EQ(b.rd_pattern, a.rd_pattern);
  EXPECT_EQ(b.rd_period, a.rd_period);
  EXPECT_FALSE(look_from_json(to_json(look(1, "undetermined", -1, "none"))).rd_period);
  // A margin that is not a number survives the file as "never inside a rule".
  const Look nan = look_from_json(to_json(look(2, "undetermined", std::nan(""), "none")));
  EXPECT_LT(nan.margin, -1e300);
}

}  // namespace
}  // namespace amoeba::analysis
