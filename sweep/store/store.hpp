#pragma once
// The sweep database (schema in schemas/sweep.sql): points, their state and results.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/plan/plan.hpp"
#include "sweep/store/point_state.hpp"
#include "sweep/store/sqlite.hpp"

namespace amoeba::sweep {

inline constexpr int kSchemaVersion = 3;
// The oldest version this build opens: read-write upgrades it in place, read-only reads it as
// the current version (without writing to it).
inline constexpr int kOldestSchemaVersion = 1;

// A database file with no sweep in it yet (empty, or an orchestrator is creating it right now):
// a DbError for the orchestrator and the tests that wait for it, bad input for a reader.
struct NoSweepYet : DbError {
  using DbError::DbError;
};

struct PointRow {
  std::string id;
  PointState state = PointState::Pending;
  int attempts = 0;
  std::filesystem::path run_dir;
  std::optional<std::int64_t> worker_pid;
  nlohmann::json scene;
  double sim_end = 0;                 // 0 when the scene does not say
  std::optional<std::string> preset;  // the preset it runs at (column preset)
};

// (column, value) pairs for an update; column names come from this module's code only.
using Fields = std::vector<std::pair<const char*, Value>>;

// The task of a point in flight (table tasks).
struct TaskRow {
  std::string point_id;
  std::string launch;
  int slot = 0;
  std::string backend;  // local | slurm
  std::string handle;   // "" until known
  bool analysis_only = false;
};

// A point about to be handed to a backend.
struct StartedAttempt {
  std::string point_id;
  PointState state;  // running, or analyzing for an analysis-only attempt
  int attempts = 0;
  TaskRow task;
};

// The orchestrator row, for status and refusals.
struct OrchestratorRow {
  std::optional<std::int64_t> pid;
  std::string host, command, started_at, stopped_at, engine_version;
  int workers = 0;
  bool stopped_cleanly = false;
};

// The sim_status of a point whose run the model itself stopped (e.g. negative tension): stored
// as failed and never retried, yet an outcome of the model, not a failure of the sweep.
inline constexpr const char* kIllPosed = "ill_posed";

struct FailedPoint {
  std::string id, axes;
  int attempts = 0;
  std::string reason;
};

class Store {
 public:
  // ReadWrite creates the database and its schema if needed. An existing file that is not a
  // sweep database of this schema version is refused with InputError (exit 2), untouched; the
  // message names the file by `option`, the command-line key it came from.
  Store(const std::filesystem::path& db, Database::Mode mode, const std::string& option = "--db");

  // An existing file must be a sweep database of this schema version before anything writes
  // to it (SQLite would add our tables to anyone's database): else InputError naming it.
  static void check_file(const std::filesystem::path& db, const std::string& option = "--db");
  static std::filesystem::path runs_dir_for(const std::filesystem::path& db);
  static std::filesystem::path lock_path_for(const std::filesystem::path& db);

  Database& db() { return db_; }

  // The sweep file and its points in one transaction, so that a reader sees both or neither;
  // returns how many points were new.
  int save_sweep(const Plan& plan, const std::filesystem::path& source, const nlohmann::json& doc,
                 const std::filesystem::path& runs_dir, const std::vector<Point>& points);
  Limits limits();

  // Inserts the points not yet stored; returns how many were new.
  int add_points(const std::vector<Point>& points, const std::filesystem::path& runs_dir);

  std::vector<PointRow> rows_in(const std::vector<PointState>& states);
  std::optional<PointRow> row(const std::string& id);
  std::map<PointState, int> counts();  // state -> rows (states without rows absent)

  // One transaction: sets the fields and updated_at of one point (and its state).
  void update(const std::string& id, const Fields& fields);
  void update(const std::string& id, PointState state, const Fields& fields);

  // reclassify: every point whose simulation finished goes back to analyzing.
  void mark_for_reanalysis();

  // One transaction for all: each point's state, attempts and engine build, and its task row.
  void start_attempts(const std::vector<StartedAttempt>& attempts, const std::string& engine);
  // The backend's names for them (local: the worker pid, also kept in points.worker_pid).
  void set_handles(const std::vector<std::pair<std::string, std::string>>& handles, bool pids);
  std::vector<TaskRow> tasks();
  // One transaction: the point takes its new state and fields and its task row goes, if the
  // row still names `launch`; false (nothing written) for a stale or repeated result.
  bool settle(const std::string& id, const std::string& launch, PointState state,
              const Fields& fields);

  std::optional<OrchestratorRow> orchestrator();
  std::optional<double> mean_finished_wall_seconds();
  std::vector<FailedPoint> failures();
  // Failed points but the model's own stops (kIllPosed): a sweep holding any exits
  // kExitPointsFailed.
  int failures_not_ill_posed();
  // Points re-run at a finer preset than their scene's: "fast -> default" -> how many.
  std::map<std::string, int> preset_escalations();
  // Finished points by how they ended (end, settled, extended, cap): count, simulated seconds
  // reached and planned (time.end).
  struct RunLengths {
    int points = 0;
    double reached = 0, planned = 0;
  };
  std::map<std::string, RunLengths> run_lengths();
  // name, source_path, runs_dir of the sweep, if saved.
  std::optional<std::vector<std::string>> sweep_summary();
  // The sweep file as it was read when the sweep started, if saved.
  std::optional<nlohmann::json> sweep_document();

  // Engine builds that produced the finished points, with their counts.
  std::map<std::string, int> finished_engine_versions();

  void claim_orchestrator(const std::string& command, int workers, const std::string& engine);
  void release_orchestrator();

 private:
  int insert_points(const std::vector<Point>& points, const std::filesystem::path& runs_dir);
  Database db_;
};

// Columns extracted from `amoeba analyze` output (the whole JSON is kept too).
Fields analysis_fields(const nlohmann::json& analysis);

std::string utc_now();  // ISO 8601, seconds

}  // namespace amoeba::sweep
