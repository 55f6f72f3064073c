// The retry and state policy on its own: each outcome of an attempt, the state it leads to.
#include <gtest/gtest.h>

#include "cli/command.hpp"
#include "sweep/orchestrator/policy.hpp"

namespace {

using namespace amoeba::sweep;

const Limits kLimits{60, 1, std::nullopt};  // 60 s per process, one retry

TaskResult simulated(int code, bool signaled = false) {
  TaskResult r;
  r.point = "p";
  r.launch = "L";
  r.simulation = {true, signaled, code, false, 2.5};
  r.analysis.ran = false;
  return r;
}

TaskResult analysed_ok() {
  TaskResult r = simulated(0);
  r.analysis = {true, false, 0, false, 0.1};
  r.analysis_output = {{"motility_class", "persistent"}, {"metrics", {{"mean_speed", 0.5}}}};
  return r;
}

std::optional<Value> field(const Transition& t, const std::string& column) {
  std::optional<Value> v;
  for (const auto& [name, value] : t.fields)
    if (name == column) v = value;  // the last one counts, as in SQL
  return v;
}

std::string text(const Transition& t, const std::string& column) {
  const auto v = field(t, column);
  return v && std::holds_alternative<std::string>(*v) ? std::get<std::string>(*v) : "";
}

TEST(Policy, AFinishedAndAnalysedRunIsFinishedWithItsClass) {
  const auto t = decide(analysed_ok(), false, 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Finished);
  EXPECT_EQ(text(t, "sim_status"), "finished");
  EXPECT_EQ(text(t, "motility_class"), "persistent");
  EXPECT_FALSE(t.retry);
  EXPECT_TRUE(t.note.empty());
}

TEST(Policy, CrashesTimeoutsAndInstabilitiesRetryUntilTheLimitThenFail) {
  TaskResult segv = simulated(11, true);
  auto t = decide(segv, false, 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Pending);
  EXPECT_TRUE(t.retry);
  EXPECT_EQ(text(t, "sim_status"), "crashed");
  EXPECT_NE(text(t, "reason").find("SIGSEGV"), std::string::npos) << text(t, "reason");
  t = decide(segv, false, 2, kLimits, false);  // the retry failed too
  EXPECT_EQ(t.state, PointState::Failed);
  EXPECT_FALSE(t.retry);

  TaskResult hang = simulated(9, true);
  hang.simulation.timed_out = true;
  t = decide(hang, false, 1, kLimits, false);
  EXPECT_EQ(text(t, "sim_status"), "timeout");
  EXPECT_EQ(text(t, "reason"), "timeout: no result after 1m00s wall (killed)");

  TaskResult unstable = simulated(amoeba::kExitUnstable);
  unstable.sim_state = "unstable";
  unstable.sim_reason = "diffusion: s negative at cell (1, 2)";
  t = decide(unstable, false, 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Pending);
  EXPECT_EQ(text(t, "reason"), "unstable: diffusion: s negative at cell (1, 2)");
}

TaskResult unstable_run(const std::string& cause) {
  TaskResult r = simulated(amoeba::kExitUnstable);
  r.sim_state = "unstable";
  r.sim_reason = "levelset: phi left [0, 1]";
  r.sim_cause = cause;
  return r;
}

TEST(Policy, ANumericalInstabilityRerunsAtTheNextFinerPresetWhateverTheRetryLimit) {
  const Limits no_retries{60, 0, std::nullopt};
  auto t = decide(unstable_run("numerical"), false, 1, no_retries, false, "fast");
  EXPECT_EQ(t.state, PointState::Pending);
  EXPECT_TRUE(t.retry);
  EXPECT_EQ(text(t, "preset"), "default");
  EXPECT_EQ(text(t, "sim_status"), "unstable");
  EXPECT_NE(t.note.find("finer preset 'default'"), std::string::npos) << t.note;
  t = decide(unstable_run("numerical"), false, 2, no_retries, false, "default");
  EXPECT_EQ(text(t, "preset"), "accurate");
  EXPECT_TRUE(t.retry);
  // At the finest preset (or with none) the ordinary retry limit decides, preset unchanged.
  for (const auto& preset :
       {std::optional<std::string>("accurate"), std::optional<std::string>()}) {
    t = decide(unstable_run("numerical"), false, 3, no_retries, false, preset);
    EXPECT_EQ(t.state, PointState::Failed);
    EXPECT_FALSE(field(t, "preset").has_value());
  }
  // An instability from an earlier build (no cause recorded) counts as numerical.
  EXPECT_EQ(text(decide(unstable_run(""), false, 1, no_retries, false, "fast"), "preset"),
            "default");
}

TEST(Policy, AModelStopIsAResultAndIsNeverRetried) {
  TaskResult r = unstable_run("model");
  r.sim_reason = "tension: sigma reaches -0.1 < 0: negative cortical tension";
  const auto t = decide(r, false, 1, kLimits, false, "fast");
  EXPECT_EQ(t.state, PointState::Failed);
  EXPECT_FALSE(t.retry);
  EXPECT_EQ(text(t, "sim_status"), "ill_posed");
  EXPECT_EQ(text(t, "reason"), "ill-posed model: " + r.sim_reason);
  EXPECT_FALSE(field(t, "preset").has_value());
}

TEST(Policy, ABadSceneFailsAtOnceWithTheEngineMessage) {
  TaskResult bad = simulated(amoeba::kExitBadInput);
  bad.sim_message = "scene.domain.N: must be an integer in [8, 4096]";
  const auto t = decide(bad, false, 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Failed);
  EXPECT_FALSE(t.retry);
  EXPECT_EQ(text(t, "reason"), "bad scene: scene.domain.N: must be an integer in [8, 4096]");
}

TEST(Policy, AStopIsAnInterruptionNotAFailure) {
  // The orchestrator stopped it, or its task was asked to stop (scancel, a time limit).
  TaskResult stopped = simulated(amoeba::kExitInterrupted);
  EXPECT_EQ(decide(stopped, false, 1, kLimits, true).state, PointState::Interrupted);
  stopped.stop_requested = true;
  const auto t = decide(stopped, false, 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Interrupted);
  EXPECT_FALSE(t.retry);
  // Exit 4 that nobody in the sweep asked for: a failed attempt, retried.
  const auto outside = decide(simulated(amoeba::kExitInterrupted), false, 1, kLimits, false);
  EXPECT_EQ(outside.state, PointState::Pending);
  EXPECT_EQ(text(outside, "sim_status"), "interrupted");
}

TEST(Policy, AFullDiskInterruptsThePointKeepsItsAttemptsAndStopsTheSweep) {
  TaskResult full = simulated(amoeba::kExitDiskFull);
  full.sim_message = "amoeba run: the disk is full (run: write failed)";
  // Even on its last attempt: the disk, not the point, failed.
  const auto t = decide(full, false, kLimits.max_retries + 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Interrupted);
  EXPECT_FALSE(t.retry) << "continued from its checkpoint, not a new attempt";
  EXPECT_TRUE(t.stop_sweep);
  EXPECT_EQ(text(t, "sim_status"), "disk_full");
  EXPECT_NE(text(t, "reason").find("the disk is full"), std::string::npos) << text(t, "reason");
  // Any other I/O failure (exit 1) is a crash, retried and then failed.
  const auto crash =
      decide(simulated(amoeba::kExitFailure), false, kLimits.max_retries + 1, kLimits, false);
  EXPECT_EQ(crash.state, PointState::Failed);
  EXPECT_FALSE(crash.stop_sweep);
}

TEST(Policy, ATaskThatLeftNoResultContinuesFromItsCheckpoint) {
  const auto t = decide(std::nullopt, false, 2, kLimits, false);
  EXPECT_EQ(t.state, PointState::Interrupted);
  EXPECT_FALSE(t.retry) << "not a failed attempt: attempts do not run out on cancellations";
  EXPECT_EQ(decide(std::nullopt, true, 1, kLimits, false).state, PointState::Analyzing);
}

TEST(Policy, ASimulationDoneButNotAnalysedIsAnalysedAgain) {
  TaskResult r = simulated(0);  // stopped before the analysis started
  r.stop_requested = true;
  auto t = decide(r, false, 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Analyzing);
  EXPECT_EQ(text(t, "sim_status"), "finished");
  r.analysis = {true, true, 15, false, 0.1};  // the analysis was stopped mid-way
  EXPECT_EQ(decide(r, false, 1, kLimits, false).state, PointState::Analyzing);
  // A run found finished by an earlier attempt is not simulated again, only analysed.
  TaskResult found = analysed_ok();
  found.simulation.ran = false;
  t = decide(found, false, 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Finished);
  EXPECT_FALSE(field(t, "wall_seconds")) << "no simulation: its wall time is not this attempt's";
}

TEST(Policy, ABrokenAnalysisFailsWithoutRetry) {
  TaskResult r = analysed_ok();
  r.analysis = {true, false, 2, false, 0.1};
  r.analysis_message = "run.h5: not a run file";
  auto t = decide(r, false, 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Failed);
  EXPECT_EQ(text(t, "reason"), "analysis failed: exit code 2: run.h5: not a run file");
  r = analysed_ok();
  r.analysis_output = nullptr;
  EXPECT_EQ(text(decide(r, false, 1, kLimits, false), "reason"),
            "analysis: output is not a JSON object");
}

// Early stop: how the run ended goes into the row; a run left between two pieces continues.
TEST(Policy, ARunInPiecesRecordsHowItEndedOrContinuesBetweenPieces) {
  TaskResult r = analysed_ok();
  r.in_pieces = true;
  r.ended_by = "settled";
  r.t_reached = 400;
  auto t = decide(r, false, 1, kLimits, false);
  EXPECT_EQ(t.state, PointState::Finished);
  EXPECT_EQ(text(t, "ended_by"), "settled");
  ASSERT_TRUE(field(t, "t_reached"));
  EXPECT_EQ(std::get<double>(*field(t, "t_reached")), 400);
  // Reclassifying leaves how it ended alone.
  TaskResult again = analysed_ok();
  again.simulation.ran = false;
  EXPECT_FALSE(field(decide(again, true, 1, kLimits, false), "ended_by"));

  // Stopped after a piece, before its look: interrupted, not "analyzing" (the run is not done).
  TaskResult between = simulated(0);
  between.in_pieces = true;
  between.sim_state = "paused";
  between.stop_requested = true;
  EXPECT_EQ(decide(between, false, 1, kLimits, false).state, PointState::Interrupted);
  between.sim_state = "finished";  // at time.end, but an undetermined class may extend it
  EXPECT_EQ(decide(between, false, 1, kLimits, false).state, PointState::Interrupted);
  between.analysis = {true, true, 15, false, 0.1};  // the look was stopped mid-way
  EXPECT_EQ(decide(between, false, 1, kLimits, false).state, PointState::Interrupted);
  // A look that fails on its own is the analysis failing.
  TaskResult broken = simulated(0);
  broken.in_pieces = true;
  broken.sim_state = "paused";
  broken.analysis = {true, false, 2, false, 0.1};
  const auto failed = decide(broken, false, 1, kLimits, false);
  EXPECT_EQ(failed.state, PointState::Failed);
  EXPECT_EQ(text(failed, "sim_status"), "paused") << "not a finished run: reclassify skips it";
}

}  // namespace
