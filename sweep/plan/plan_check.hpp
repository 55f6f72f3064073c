#pragma once
// What a sweep file must mean, beyond its form (plan.hpp): its base is a scene, every `set` and
// axis pointer names a key the scene schema declares, and every point is a scene the engine
// accepts (its own validator, in-process) whose run is long enough to be classified. A sweep
// is checked whole before anything is written: a mistake costs no simulation. Failures are
// InputError (exit 2) naming the sweep key, the point and the rule.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/plan/plan.hpp"

namespace amoeba::sweep {

// The base is a scene, not a sweep file or other JSON, and every pointer of `set` and the axes
// of `doc` names a declared scene key (a typo is answered with the nearest one).
void check_scene_keys(const Plan& plan, const nlohmann::json& doc);

// Every point as `amoeba run` would load it in its run folder under `runs_dir`, and long enough
// for the analysis' window.
void check_points(const Plan& plan, const std::vector<Point>& points,
                  const std::filesystem::path& runs_dir);

}  // namespace amoeba::sweep
