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

#include "sweep/plan.hpp"
#include "sweep/sqlite.hpp"

namespace amoeba::sweep {

inline constexpr int kSchemaVersion = 1;

struct PointRow {
  std::string id;
  std::string state;
  int attempts = 0;
  std::filesystem::path run_dir;
  std::optional<std::int64_t> worker_pid;
  nlohmann::json scene;
  double sim_end = 0;  // 0 when the scene does not say
};

// (column, value) pairs for an update; column names come from this module's code only.
using Fields = std::vector<std::pair<const char*, Value>>;

class Store {
 public:
  // ReadWrite creates the database and its schema if needed. An existing file that is not a
  // sweep database of this schema version is refused with BadInput (exit 2), untouched.
  Store(const std::filesystem::path& db, Database::Mode mode);

  // An existing file must be a sweep database of this schema version before anything writes
  // to it (SQLite would add our tables to anyone's database): else BadInput naming it.
  static void check_file(const std::filesystem::path& db);
  static std::filesystem::path runs_dir_for(const std::filesystem::path& db);
  static std::filesystem::path lock_path_for(const std::filesystem::path& db);

  Database& db() { return db_; }

  void save_sweep(const Plan& plan, const std::filesystem::path& source, const nlohmann::json& doc,
                  const std::filesystem::path& runs_dir);
  Limits limits();

  // Inserts the points not yet stored; returns how many were new.
  int add_points(const std::vector<Point>& points, const std::filesystem::path& runs_dir);

  std::vector<PointRow> rows_in(const std::vector<std::string>& states);
  std::map<std::string, int> counts();  // state -> rows

  // One transaction: sets the fields and updated_at of one point.
  void update(const std::string& id, const Fields& fields);

  // Engine builds that produced the finished points, with their counts.
  std::map<std::string, int> finished_engine_versions();

  void claim_orchestrator(const std::string& command, int workers, const std::string& engine);
  void release_orchestrator();

 private:
  Database db_;
};

// Columns extracted from `amoeba analyze` output (the whole JSON is kept too).
Fields analysis_fields(const nlohmann::json& analysis);

std::string utc_now();  // ISO 8601, seconds

}  // namespace amoeba::sweep
