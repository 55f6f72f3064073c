#include "sweep/orchestrator/policy.hpp"

#include "cli/command.hpp"
#include "scene/preset_table.hpp"
#include "sweep/orchestrator/progress.hpp"

namespace amoeba::sweep {

namespace {

Transition failed_simulation(const TaskResult& r, int attempts, const Limits& limits,
                             const std::optional<std::string>& preset) {
  const ProcessEnd& sim = r.simulation;
  std::string status, reason;
  bool retryable = true;
  std::optional<std::string> finer;
  if (sim.timed_out) {
    status = "timeout";
    reason = "timeout: no result after " + format_duration(limits.timeout_s) + " wall (killed)";
  } else if (!sim.signaled && sim.code == kExitBadInput) {
    // The engine rejected the scene: the same scene would be rejected again.
    status = "bad_scene";
    reason = "bad scene: " + r.sim_message;
    retryable = false;
  } else if (!sim.signaled && sim.code == kExitUnstable) {
    const std::string why = r.sim_reason.empty() ? "(no reason recorded)" : r.sim_reason;
    if (r.sim_cause == "model") {
      // No resolution makes an ill-posed interface well-posed: the stop is the outcome.
      status = kIllPosed;
      reason = "ill-posed model: " + why;
      retryable = false;
    } else {
      status = "unstable";
      reason = "unstable: " + why;
      if (preset) finer = finer_preset(*preset);
    }
  } else if (!sim.signaled && sim.code == kExitOutOfMemory) {
    // The same scene under the same limit asks for the same memory: no retry.
    status = "out_of_memory";
    reason =
        "out of memory" +
        (limits.memory_mb > 0 ? " (limits.memory_mb = " + std::to_string(limits.memory_mb) + " MB)"
                              : std::string()) +
        ": " + r.sim_message;
    retryable = false;
  } else if (!sim.signaled && sim.code == kExitInterrupted) {
    status = "interrupted";
    reason = "interrupted by a signal from outside the sweep";
  } else {
    status = "crashed";
    reason = "crashed: " + sim.describe();
  }
  const bool retry = finer || (retryable && attempts <= limits.max_retries);
  Transition t{retry ? PointState::Pending : PointState::Failed,
               {{"worker_pid", Value{}},
                {"sim_status", status},
                {"exit_code", sim.exit_code()},
                {"reason", reason},
                {"log_tail", r.log_tail}},
               "attempt " + std::to_string(attempts) + ": " + reason +
                   (finer   ? " (re-run afresh at the finer preset '" + *finer + "')"
                    : retry ? " (will retry)"
                            : ""),
               retry};
  if (finer) t.fields.push_back({"preset", *finer});
  return t;
}

// The simulation is done (in this attempt or an earlier one); the analysis decides. `fields`
// (the simulation's, and worker_pid cleared) go with whatever state it leads to.
Transition analysed(const TaskResult& r, const Limits& limits, bool stopping, Fields fields) {
  const ProcessEnd& a = r.analysis;
  // How the run ended, known once its simulation is (an analysis-only task, reclassify,
  // leaves it as it was).
  if (!r.ended_by.empty())
    fields.insert(fields.end(), {{"ended_by", r.ended_by}, {"t_reached", r.t_reached}});
  if (!a.ran || (stopping && !a.ok())) {
    // Not analysed yet, or stopped while analysing: analysed again on resume.
    return {PointState::Analyzing, fields, "", false};
  }
  std::string reason;
  if (a.timed_out)
    reason = "analysis: no result after " + format_duration(limits.timeout_s) + " wall (killed)";
  else if (!a.ok())
    reason = "analysis failed: " + a.describe() + ": " + r.analysis_message;
  else if (!r.analysis_output.is_object())
    reason = "analysis: output is not a JSON object";
  if (!reason.empty()) {
    fields.insert(fields.end(), {{"reason", reason}, {"log_tail", r.log_tail}});
    return {PointState::Failed, fields, reason, false};
  }
  for (auto& f : analysis_fields(r.analysis_output)) fields.push_back(std::move(f));
  fields.insert(fields.end(), {{"reason", Value{}}, {"log_tail", Value{}}});
  return {PointState::Finished, fields, "", false};
}

}  // namespace

Transition decide(const std::optional<TaskResult>& result, bool analysis_only, int attempts,
                  const Limits& limits, bool stopping, const std::optional<std::string>& preset) {
  if (!result) {
    // No word from the task: it was killed from outside (or its node died). What it left is
    // a sealed checkpoint at worst, so the point continues from there.
    if (analysis_only) return {PointState::Analyzing, {{"worker_pid", Value{}}}, "", false};
    return {PointState::Interrupted,
            {{"worker_pid", Value{}}, {"sim_status", "interrupted"}},
            "its task ended without a result; it continues from its checkpoint",
            false};
  }
  const TaskResult& r = *result;
  const bool stop = stopping || r.stop_requested;
  if (analysis_only) return analysed(r, limits, stop, {{"worker_pid", Value{}}});
  const ProcessEnd& sim = r.simulation;
  // Early stop: a run left between two pieces (no verdict yet) by a stop continues from its
  // checkpoint and looks; a failed look is the analysis' failure (below).
  if (r.in_pieces && r.ended_by.empty() && (!sim.ran || sim.ok()) && (stop || !r.analysis.ran))
    return {PointState::Interrupted,
            {{"worker_pid", Value{}}, {"sim_status", "interrupted"}},
            "",
            false};
  // A run in pieces whose look failed is not finished: it stopped where the look was.
  const char* sim_status = r.in_pieces && r.ended_by.empty() ? "paused" : "finished";
  // The task found the simulation finished by an earlier attempt it was not told about.
  if (!sim.ran)
    return analysed(r, limits, stop, {{"worker_pid", Value{}}, {"sim_status", sim_status}});
  if (sim.ok())
    return analysed(r, limits, stop,
                    {{"worker_pid", Value{}},
                     {"sim_status", sim_status},
                     {"exit_code", sim.exit_code()},
                     {"wall_seconds", sim.wall_s},
                     {"reason", Value{}},
                     {"log_tail", Value{}}});
  if (stop && !sim.timed_out && (sim.code == kExitInterrupted || sim.signaled)) {
    // Stopped on purpose: the checkpoint (if the engine got to write one) is where it continues.
    return {
        PointState::Interrupted,
        {{"worker_pid", Value{}}, {"sim_status", "interrupted"}, {"exit_code", sim.exit_code()}},
        "",
        false};
  }
  if (!sim.signaled && sim.code == kExitDiskFull) {
    const std::string reason = "the disk is full: " + r.sim_message;
    return {PointState::Interrupted,
            {{"worker_pid", Value{}},
             {"sim_status", "disk_full"},
             {"exit_code", sim.exit_code()},
             {"reason", reason}},
            reason + " (it continues from its checkpoint)",
            false,
            true};
  }
  return failed_simulation(r, attempts, limits, preset);
}

}  // namespace amoeba::sweep
