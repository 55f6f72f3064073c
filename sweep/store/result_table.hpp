#pragma once
// The results of sweeps as one table of finished points: where each lies (start, couplings,
// box, perturbation, sweep), what it became (class, shape, RD pattern) and every scalar of its
// analysis by name. Read from sweep databases, or from the small committed file a database is
// exported to (results/data/NAME.json, format in schemas/result-table.md), so that published
// numbers can be remade without the databases.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace amoeba::sweep {

struct ResultPoint {
  std::string point_id, sweep, profile, preset;
  double kC = 0, k_sigma = 0, L = 0;
  int N = 0;
  bool perturbed = false;  // the scene's initial.perturbation has a mode or noise above zero
  // The parameter set the point belongs to: its swept keys other than the diagram's own (kC,
  // k_sigma, the start, the replicate seed), {pointer: value}; {} when the sweep varies
  // nothing else. A search's cases and any further axis (a box size, D_a) tell sets apart.
  nlohmann::json parameters = nlohmann::json::object();
  // The motility class, or "ill_posed" for a run the model itself stopped.
  std::string motility_class, shape, rd_pattern, ended_by;
  std::string engine_version, classifier_version;
  // rd_period, margin, t_reached, wall_seconds, run_file_bytes, nearest_class, metrics{},
  // features{} (scalars only: the VACF and the rules stay in the database).
  nlohmann::json analysis = nlohmann::json::object();

  // kC, k_sigma, L; rd_period, margin, t_reached, wall_seconds, run_file_bytes; a metric by its
  // bare name (mean_speed) or as metrics.NAME; features.NAME. Empty when the point has no such
  // finite number.
  std::optional<double> number(const std::string& name) const;
  // class, shape, rd_pattern, profile, sweep, preset.
  const std::string& label(const std::string& name) const;
};

struct ResultTable {
  std::vector<ResultPoint> points;
  std::size_t duplicates = 0;       // the same scene in two sources: counted once
  std::size_t unfinished = 0;       // pending, running, failed or interrupted: not counted
  std::vector<std::string> sweeps;  // names, in the order read
  // The last orchestrator session of the (first) database: what made the points, how long
  // it took on how many workers (a resumed sweep: only its last session).
  struct Session {
    std::string command, started_at, stopped_at;  // ISO 8601 UTC; stopped_at "" if it did not
    int workers = 0;
  } session;
};

// From sweep databases and exported tables (either kind, in order). Throws InputError naming
// the file when one is missing, not a sweep database or not a result table.
ResultTable load_result_table(const std::vector<std::filesystem::path>& sources);
// The table file of one database: points in enumeration order, numbers as stored.
void write_result_table(std::ostream& out, const ResultTable& table, const std::string& sweep);

// The names label() and number() know (metrics.* and features.* are open-ended).
const std::vector<std::string>& result_label_fields();
bool is_result_number(const std::string& name);

}  // namespace amoeba::sweep
