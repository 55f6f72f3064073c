#pragma once
// The retry and state policy: what an attempt's outcome means for its point. Pure: no files,
// no database, no clock; the loop applies the transition through the store.
#include <optional>
#include <string>

#include "sweep/plan/plan.hpp"
#include "sweep/store/sqlite.hpp"
#include "sweep/store/store.hpp"
#include "sweep/task/task_result.hpp"

namespace amoeba::sweep {

struct Transition {
  PointState state;    // the point's new state
  Fields fields;       // columns to set with it
  std::string note;    // for stderr when the attempt did not finish ("" otherwise)
  bool retry = false;  // a failed attempt that will run again (state pending)
  // The engine found its disk full: every other point would meet the same disk, so the sweep
  // stops (amoeba resume once space is freed).
  bool stop_sweep = false;
};

// `result` is the attempt's result file, or nullopt if its task ended without one (killed,
// cancelled, its node lost): that is an interruption, continued from the checkpoint, and costs
// no attempt. `attempts` counts this one; `stopping`: the orchestrator is stopping the task;
// `preset`: the accuracy preset the attempt ran at (nullopt: its scene names none). A numerical
// instability at a preset with a finer one re-runs the point afresh at that finer preset (the
// transition sets column preset), whatever max_retries says: the chain of presets is finite. A
// model stop (the equations ill-posed, e.g. negative tension) is a result and never retried.
// A full disk is not the point's fault: it is interrupted (continued from its sealed checkpoint,
// no attempt spent) and the sweep stops.
Transition decide(const std::optional<TaskResult>& result, bool analysis_only, int attempts,
                  const Limits& limits, bool stopping,
                  const std::optional<std::string>& preset = std::nullopt);

}  // namespace amoeba::sweep
