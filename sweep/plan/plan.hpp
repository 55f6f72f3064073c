#pragma once
// A sweep file (schemas/sweep.schema.json) read into the set of points it stands for.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/run_length.hpp"
#include "input/input_error.hpp"  // what a bad sweep file or argument throws ("KEY.PATH: RULE")

namespace amoeba::sweep {

// Bounds that keep a sweep file from asking for absurd amounts of work or memory.
inline constexpr long long kMaxAxisValues = 10000;
inline constexpr long long kMaxPoints = 100000;
inline constexpr long long kMaxCases = 1000;
inline constexpr double kMaxTimeout = 1e7;  // wall seconds per attempt

struct Axis {
  std::string name;     // as written in the sweep file (kC, profile, /species/a/D)
  std::string pointer;  // JSON pointer into the scene
  std::vector<nlohmann::json> values;
};

struct Limits {
  double timeout_s = 3600;  // wall seconds per engine (or analysis) process of an attempt
  int max_retries = 2;      // extra attempts after a crash, timeout or instability
  // The sweep file's `run_length`: early stop and extension of each run. Absent: every run
  // goes to its scene's time.end.
  std::optional<analysis::RunLengthPolicy> run_length;
  // Address space each engine process may take, MB (RLIMIT_AS); 0: no limit. A point that
  // needs more fails as out_of_memory, not retried.
  int memory_mb = 0;
};

struct Point {
  std::string id;        // point_id(scene)
  nlohmann::json scene;  // base scene with `set`, this point's case and axis values applied
  nlohmann::json axes;   // {pointer: value} for every axis and every key of its case
};

struct Plan {
  std::string name;
  nlohmann::json base;  // base scene after `set`
  std::vector<Axis> axes;
  // The sweep file's `cases`: parameter sets, each {pointer: value}, every one crossed with the
  // axes (a search over sets that are not a Cartesian product). Empty: one case, the base.
  std::vector<nlohmann::json> cases;
  Limits limits;
  nlohmann::json document;  // the sweep file as read (load_plan only)

  // Each case (in order) crossed with the Cartesian product of the axes (the last axis varies
  // fastest), so that one parameter set's points are run together.
  std::vector<Point> points() const;
};

// The parameter set of a point from its axes ({pointer: value}): every key but the phase
// diagram's own coordinates (the axes kC, k_sigma, profile and replicates), so a search's
// cases and any further axis (a box size, a diffusivity) tell sets apart.
nlohmann::json parameter_set(const nlohmann::json& axes);

// The `limits` object of a sweep file (also as the database stores it), validated.
Limits parse_limits(const nlohmann::json& spec, const std::string& path);

// The `run_length` object of a sweep file (or of a task file, which repeats it), validated;
// `path` names it in the error.
analysis::RunLengthPolicy parse_run_length(const nlohmann::json& spec, const std::string& path);

// Reads and validates a sweep file; a relative `base` path is taken from the file's folder.
Plan load_plan(const std::filesystem::path& file);
Plan parse_plan(const nlohmann::json& doc, const std::filesystem::path& folder,
                const std::string& default_name);

}  // namespace amoeba::sweep
