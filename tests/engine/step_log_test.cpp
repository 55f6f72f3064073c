// The step log (scene/step_log.hpp): quantiles within one bin of the exact ones on a known
// distribution, extremes and mean exact, and on a real simulation every step counted once under
// the limiter that set it (a fixed dt: all time.dt; a dt the caller gave: its own; the frozen
// IMEX scene: the error estimate while a patch grows, at least one step landed on an output
// time, and a stability limit counted at every step).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "scene/step_log.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

using testing::patched;
using testing::preliminary_scene;
using testing::scene_from;

TEST(StepLog, QuantilesWithinOneBinExtremesAndMeanExact) {
  StepLog log;
  std::vector<double> dts;
  // Log-uniform over three decades, deterministic.
  for (int i = 0; i < 3000; ++i) dts.push_back(1e-4 * std::pow(10.0, 3.0 * (i + 0.5) / 3000));
  double sum = 0;
  for (std::size_t i = 0; i < dts.size(); ++i) {
    log.record(dts[i], i % 3 ? "error estimate" : "diffusion", i % 3 == 0, i % 100 == 0,
               i % 2 ? 2 * dts[i] : std::numeric_limits<double>::infinity(), "diffusion");
    sum += dts[i];
  }
  const double bin = std::pow(10.0, 1.0 / 25);  // one bin's ratio
  for (double q : {0.05, 0.5, 0.95}) {
    const double exact = dts[static_cast<std::size_t>(q * dts.size())];
    EXPECT_LT(std::abs(std::log(log.dt().quantile(q) / exact)), std::log(bin)) << "q = " << q;
  }
  const auto s = log.summary();
  EXPECT_EQ(s["steps"].get<long>(), 3000);
  EXPECT_EQ(s["dt_min"].get<double>(), dts.front());
  EXPECT_EQ(s["dt_max"].get<double>(), dts.back());
  EXPECT_NEAR(s["dt_mean"].get<double>(), sum / 3000, 1e-15);
  EXPECT_EQ(s["truncated"].get<long>(), 30);
  EXPECT_EQ(s["limited_by"]["stability: diffusion"].get<long>(), 1000);
  EXPECT_EQ(s["limited_by"]["error estimate"].get<long>(), 2000);
  // Only finite stability limits are counted: every second step here.
  EXPECT_EQ(s["stability_limited_by"]["diffusion"].get<long>(), 1500);
  EXPECT_LT(std::abs(std::log(s["stability_dt_median"].get<double>() / (2 * dts[1500]))),
            2 * std::log(bin));
}

TEST(StepLog, EmptyLogHasNoQuantile) {
  StepLog log;
  EXPECT_EQ(log.dt().quantile(0.5), 0.0);
  EXPECT_EQ(log.summary()["steps"].get<long>(), 0);
}

long counted(const StepLog& log) {
  long n = 0;
  const auto s = log.summary();  // kept: a range-for would not extend an inner temporary
  for (const auto& [name, count] : s["limited_by"].items()) n += count.get<long>();
  return n;
}

TEST(StepLog, FixedDtStepsAreAllTimeDt) {
  Simulation sim(scene_from(patched(preliminary_scene(), {{"time", {{"dt", 5e-4}}}})));
  for (int n = 0; n < 50; ++n) sim.step(sim.next_dt(1e9));
  const auto s = sim.step_log().summary();
  EXPECT_EQ(s["steps"].get<long>(), 50);
  EXPECT_EQ(s["limited_by"]["time.dt"].get<long>(), 50);
  EXPECT_EQ(s["dt_median"].get<double>(), 5e-4);  // clamped to the exact extremes
}

TEST(StepLog, AStepNotChosenByThePolicyIsBookedAsTheCallers) {
  Simulation sim(scene_from(patched(preliminary_scene(), {{"time", {{"dt", 5e-4}}}})));
  sim.step(sim.next_dt(1e9));
  sim.step(2e-4);  // no next_dt() before it
  const auto s = sim.step_log().summary();
  EXPECT_EQ(s["limited_by"]["time.dt"].get<long>(), 1);
  EXPECT_EQ(s["limited_by"]["given by the caller"].get<long>(), 1);
  EXPECT_EQ(s["dt_min"].get<double>(), 2e-4);
}

TEST(StepLog, AdaptiveStepsNameTheirLimiterAndTheLandings) {
  const nlohmann::json imex = {{"time", {{"integrator", "imex"}}},
                               {"domain", {{"N", 32}}},
                               {"effects", {{"diffusion", {{"scheme", "subcycled_cytosol"}}}}}};
  Simulation sim(scene_from(patched(preliminary_scene(), imex)));
  int landings = 0;
  for (double t_stop : {0.5, 1.0, 1.5, 2.0}) {
    while (sim.state().t < t_stop - 1e-12) sim.step(sim.next_dt(t_stop));
    ++landings;
  }
  const StepLog& log = sim.step_log();
  EXPECT_EQ(log.steps(), sim.state().step);
  EXPECT_EQ(counted(log), log.steps());
  const auto s = log.summary();
  EXPECT_GT(s["limited_by"].value("error estimate", 0L), 0) << s.dump();
  // Explicit diffusion and the reactions' explicit losses are the stability limits here.
  long stability = 0;
  for (const auto& [name, count] : s["stability_limited_by"].items())
    stability += count.get<long>();
  EXPECT_EQ(stability, log.steps());
  EXPECT_GE(s["truncated"].get<long>(), 1);
  EXPECT_LE(s["truncated"].get<long>(), landings);
}

}  // namespace
}  // namespace amoeba
