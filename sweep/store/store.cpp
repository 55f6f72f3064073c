#include "sweep/store/store.hpp"

#include <unistd.h>

#include <cstring>
#include <ctime>
#include <fstream>

#include "amoeba/sweep_embedded.hpp"

namespace amoeba::sweep {

using nlohmann::json;

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void Store::check_file(const std::filesystem::path& db, const std::string& option) {
  const std::string name = option + ": '" + db.string() + "'";
  std::error_code ec;
  if (std::filesystem::is_directory(db, ec))
    throw InputError(name + " is a directory, not a database");
  const auto size = std::filesystem::file_size(db, ec);
  if (ec || size == 0) return;  // new (or empty: SQLite treats it as new)
  char header[16] = {};
  std::ifstream(db, std::ios::binary).read(header, sizeof header);
  if (std::memcmp(header, "SQLite format 3", 16) != 0)
    throw InputError(name + " is not an SQLite database");
  try {
    Database probe(db, Database::Mode::ReadOnly);
    // No tables at all: new, or an orchestrator is creating it right now (the lock decides).
    auto any = probe.prepare("SELECT count(*) FROM sqlite_master WHERE type = 'table'");
    any.step();
    if (any.integer(0) == 0) return;
    if (!probe.has("schema_version"))
      throw InputError(name +
                       " is an SQLite database but not a sweep database (no schema_version)");
    auto q = probe.prepare("SELECT version FROM schema_version");
    if (!q.step()) throw InputError(name + " is not a sweep database (empty schema_version)");
    if (q.integer(0) < kOldestSchemaVersion || q.integer(0) > kSchemaVersion)
      throw InputError(name + " has schema version " + std::to_string(q.integer(0)) +
                       ", this build reads versions " + std::to_string(kOldestSchemaVersion) +
                       " to " + std::to_string(kSchemaVersion));
  } catch (const DbError& e) {
    throw InputError(name + " is a damaged or unreadable database (" + e.what() + ")");
  }
}

namespace {

int schema_version_of(Database& db) {
  auto q = db.prepare("SELECT version FROM schema_version");
  return q.step() ? static_cast<int>(q.integer(0)) : 0;
}

// The preset a point's planned scene names (NULL if none): SQL over column scene_json.
constexpr const char* kScenePreset =
    "(CASE WHEN json_type(scene_json, '$.preset') = 'text' "
    "THEN json_extract(scene_json, '$.preset') END)";

// How a point of an earlier build ended: before version 3 every finished run ran to its end.
constexpr const char* kEndedByBefore3 =
    "(CASE WHEN state = 'finished' AND sim_status = 'finished' THEN 'end' END)";
constexpr const char* kReachedBefore3 =
    "(CASE WHEN state = 'finished' AND sim_status = 'finished' THEN sim_end END)";

// Version 1 -> 2: the preset column, filled from each point's scene. 2 -> 3: ended_by and
// t_reached (early stop and extension).
void upgrade_schema(Database& db) {
  if (schema_version_of(db) == 1) {
    db.exec("ALTER TABLE points ADD COLUMN preset TEXT");
    db.exec(std::string("UPDATE points SET preset = ") + kScenePreset);
    db.exec("UPDATE schema_version SET version = 2");
  }
  if (schema_version_of(db) == 2) {
    db.exec("ALTER TABLE points ADD COLUMN ended_by TEXT");
    db.exec("ALTER TABLE points ADD COLUMN t_reached REAL");
    db.exec(std::string("UPDATE points SET ended_by = ") + kEndedByBefore3 +
            ", t_reached = " + kReachedBefore3);
    db.exec("UPDATE schema_version SET version = 3");
  }
}

NoSweepYet no_sweep_yet(const std::string& option, const std::filesystem::path& db) {
  return NoSweepYet(option + ": '" + db.string() +
                    "' is not a sweep database (empty, or no sweep has run into it)");
}

}  // namespace

Store::Store(const std::filesystem::path& db, Database::Mode mode, const std::string& option)
    : db_((check_file(db, option), db), mode) {
  if (mode == Database::Mode::ReadWrite)
    db_.transaction([&] {
      db_.exec(kSchemaSql);
      upgrade_schema(db_);
    });
  // Read-only, an empty file or one without tables is no sweep yet: the reader's input is bad.
  if (!db_.has("schema_version")) throw no_sweep_yet(option, db);
  const int version = schema_version_of(db_);
  if (version == 0)
    throw DbError("'" + db.string() + "' is not a sweep database (no schema_version)");
  if (version < kSchemaVersion && mode == Database::Mode::ReadOnly) {
    // A reader sees an older file as the current version without writing to it: a temporary
    // view (temp objects shadow the file's) adds the columns, as the upgrade would fill them.
    std::string added;
    if (version < 2) added += std::string(", ") + kScenePreset + " AS preset";
    if (version < 3)
      added += std::string(", ") + kEndedByBefore3 + " AS ended_by, " + kReachedBefore3 +
               " AS t_reached";
    db_.exec("CREATE TEMP VIEW points AS SELECT *" + added + " FROM main.points");
  }
  // Tables but neither a sweep nor a point: an orchestrator has made the schema and not yet
  // committed its plan (which comes in one transaction), so there is nothing to read yet.
  if (mode == Database::Mode::ReadOnly &&
      !db_.prepare("SELECT 1 FROM sweep UNION ALL SELECT 1 FROM points LIMIT 1").step())
    throw no_sweep_yet(option, db);
}

std::filesystem::path Store::runs_dir_for(const std::filesystem::path& db) {
  return db.parent_path() / (db.stem().string() + ".runs");
}

std::filesystem::path Store::lock_path_for(const std::filesystem::path& db) {
  return db.string() + ".lock";
}

int Store::save_sweep(const Plan& plan, const std::filesystem::path& source, const json& doc,
                      const std::filesystem::path& runs_dir, const std::vector<Point>& points) {
  int added = 0;
  db_.transaction([&] {
    db_.prepare(
           "INSERT INTO sweep (id, name, source_path, sweep_json, runs_dir, timeout_s, "
           "max_retries, "
           "updated_at) VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, ?7) ON CONFLICT (id) DO UPDATE SET "
           "name = ?1, source_path = ?2, sweep_json = ?3, runs_dir = ?4, timeout_s = ?5, "
           "max_retries = ?6, updated_at = ?7")
        .bind_all(plan.name, source.string(), doc.dump(), runs_dir.string(), plan.limits.timeout_s,
                  plan.limits.max_retries, utc_now())
        .run();
    added = insert_points(points, runs_dir);
  });
  return added;
}

Limits Store::limits() {
  auto q = db_.prepare("SELECT timeout_s, max_retries, sweep_json FROM sweep");
  if (!q.step()) throw DbError("the database holds no sweep (run `amoeba sweep` first)");
  Limits limits{*q.real(0), static_cast<int>(q.integer(1)), std::nullopt};
  // The run-length policy lives in the sweep file as given (it was validated then).
  const json doc = json::parse(q.text(2), nullptr, false);
  // So are the memory limit (no column of its own) and the run-length policy.
  // A null key is an absent one, as the sweep file's reader took it.
  const auto given = [&](const char* key) {
    return doc.is_object() && doc.contains(key) && !doc[key].is_null();
  };
  try {
    if (given("limits")) limits.memory_mb = parse_limits(doc["limits"], "sweep.limits").memory_mb;
    if (given("run_length"))
      limits.run_length = parse_run_length(doc["run_length"], "sweep.run_length");
  } catch (const InputError& e) {
    throw DbError(std::string("the stored sweep file: ") + e.what());
  }
  return limits;
}

namespace {
std::optional<double> number_at(const json& scene, const char* pointer) {
  const json::json_pointer p(pointer);
  if (!scene.contains(p) || !scene[p].is_number()) return std::nullopt;
  return scene[p].get<double>();
}
}  // namespace

int Store::add_points(const std::vector<Point>& points, const std::filesystem::path& runs_dir) {
  int added = 0;
  db_.transaction([&] { added = insert_points(points, runs_dir); });
  return added;
}

int Store::insert_points(const std::vector<Point>& points, const std::filesystem::path& runs_dir) {
  int added = 0;
  auto next = db_.prepare("SELECT COALESCE(MAX(ordinal), -1) + 1 FROM points");
  next.step();
  std::int64_t ordinal = next.integer(0);
  const json::json_pointer profile_ptr("/initial/profile");
  const std::string now = utc_now();
  for (const auto& p : points) {
    std::optional<std::string> profile, preset;
    if (p.scene.contains("preset") && p.scene["preset"].is_string())
      preset = p.scene["preset"].get<std::string>();
    if (p.scene.contains(profile_ptr)) {
      const auto& v = p.scene[profile_ptr];
      profile = v.is_string() ? v.get<std::string>() : v.dump();
    }
    db_.prepare(
           "INSERT OR IGNORE INTO points (point_id, ordinal, kC, k_sigma, profile, axes_json, "
           "scene_json, sim_end, run_dir, created_at, updated_at, preset) "
           "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?10, ?11)")
        .bind_all(p.id, ordinal, number_at(p.scene, "/mechanics/kC"),
                  number_at(p.scene, "/mechanics/k_sigma"), profile, p.axes.dump(), p.scene.dump(),
                  number_at(p.scene, "/time/end"), (runs_dir / p.id).string(), now, preset)
        .run();
    if (db_.changes() == 1) {
      ++added;
      ++ordinal;
    }
  }
  return added;
}

namespace {
constexpr const char* kPointColumns =
    "SELECT point_id, state, attempts, run_dir, worker_pid, scene_json, COALESCE(sim_end, 0), "
    "preset FROM points ";

PointRow point_row(const Statement& q) {
  PointRow r;
  r.id = q.text(0);
  r.state = point_state_from_string(q.text(1));
  r.attempts = static_cast<int>(q.integer(2));
  r.run_dir = q.text(3);
  if (!q.is_null(4)) r.worker_pid = q.integer(4);
  r.scene = json::parse(q.text(5));
  r.sim_end = *q.real(6);
  if (!q.is_null(7)) r.preset = q.text(7);
  return r;
}
}  // namespace

std::vector<PointRow> Store::rows_in(const std::vector<PointState>& states) {
  std::string marks;
  for (std::size_t i = 0; i < states.size(); ++i)
    marks += (i ? ", ?" : "?") + std::to_string(i + 1);
  auto q =
      db_.prepare(std::string(kPointColumns) + "WHERE state IN (" + marks + ") ORDER BY ordinal");
  for (std::size_t i = 0; i < states.size(); ++i)
    q.bind(static_cast<int>(i + 1), to_string(states[i]));
  std::vector<PointRow> rows;
  while (q.step()) rows.push_back(point_row(q));
  return rows;
}

std::optional<PointRow> Store::row(const std::string& id) {
  auto q = db_.prepare(std::string(kPointColumns) + "WHERE point_id = ?1");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return point_row(q);
}

void Store::mark_for_reanalysis() {
  db_.transaction([&] {
    db_.prepare(
           "UPDATE points SET state = 'analyzing', updated_at = ?1 "
           "WHERE sim_status = 'finished' AND state IN ('finished', 'failed')")
        .bind_all(utc_now())
        .run();
  });
}

void Store::start_attempts(const std::vector<StartedAttempt>& attempts, const std::string& engine) {
  const std::string now = utc_now();
  db_.transaction([&] {
    for (const auto& a : attempts) {
      db_.prepare(
             "UPDATE points SET state = ?2, attempts = ?3, engine_version = "
             "CASE WHEN ?4 THEN engine_version ELSE ?5 END, worker_pid = NULL, updated_at = ?6 "
             "WHERE point_id = ?1")
          .bind_all(a.point_id, to_string(a.state), a.attempts, a.task.analysis_only ? 1 : 0,
                    engine, now)
          .run();
      if (db_.changes() != 1) throw DbError("no point " + a.point_id);
      db_.prepare(
             "INSERT OR REPLACE INTO tasks (point_id, launch, slot, backend, handle, "
             "analysis_only, started_at) VALUES (?1, ?2, ?3, ?4, NULL, ?5, ?6)")
          .bind_all(a.point_id, a.task.launch, a.task.slot, a.task.backend,
                    a.task.analysis_only ? 1 : 0, now)
          .run();
    }
  });
}

void Store::set_handles(const std::vector<std::pair<std::string, std::string>>& handles,
                        bool pids) {
  db_.transaction([&] {
    for (const auto& [id, handle] : handles) {
      db_.prepare("UPDATE tasks SET handle = ?2 WHERE point_id = ?1").bind_all(id, handle).run();
      if (pids)
        db_.prepare("UPDATE points SET worker_pid = ?2 WHERE point_id = ?1")
            .bind_all(id, static_cast<long long>(std::stoll(handle)))
            .run();
    }
  });
}

std::vector<TaskRow> Store::tasks() {
  // A read-only look at a database of an earlier build, which has no tasks table yet.
  if (!db_.has("tasks")) return {};
  auto q = db_.prepare(
      "SELECT point_id, launch, slot, backend, COALESCE(handle, ''), analysis_only FROM tasks "
      "ORDER BY launch, slot");
  std::vector<TaskRow> rows;
  while (q.step())
    rows.push_back({q.text(0), q.text(1), static_cast<int>(q.integer(2)), q.text(3), q.text(4),
                    q.integer(5) != 0});
  return rows;
}

bool Store::settle(const std::string& id, const std::string& launch, PointState state,
                   const Fields& fields) {
  bool applied = false;
  db_.transaction([&] {
    db_.prepare("DELETE FROM tasks WHERE point_id = ?1 AND launch = ?2").bind_all(id, launch).run();
    if (db_.changes() != 1) return;
    Fields all = fields;
    all.insert(all.begin(), {"state", to_string(state)});
    std::string sql = "UPDATE points SET updated_at = ?1";
    for (std::size_t i = 0; i < all.size(); ++i)
      sql += std::string(", ") + all[i].first + " = ?" + std::to_string(i + 3);
    sql += " WHERE point_id = ?2";
    auto q = db_.prepare(sql);
    q.bind(1, utc_now()).bind(2, id);
    for (std::size_t i = 0; i < all.size(); ++i) q.bind(static_cast<int>(i + 3), all[i].second);
    q.run();
    applied = true;
  });
  return applied;
}

std::optional<OrchestratorRow> Store::orchestrator() {
  auto q = db_.prepare(
      "SELECT pid, host, command, workers, started_at, stopped_at, engine_version "
      "FROM orchestrator");
  if (!q.step()) return std::nullopt;
  OrchestratorRow r;
  if (!q.is_null(0)) r.pid = q.integer(0);
  r.host = q.text(1);
  r.command = q.text(2);
  r.workers = static_cast<int>(q.integer(3));
  r.started_at = q.text(4);
  r.stopped_cleanly = !q.is_null(5);
  r.stopped_at = q.text(5);
  r.engine_version = q.text(6);
  return r;
}

std::optional<double> Store::mean_finished_wall_seconds() {
  auto q = db_.prepare("SELECT AVG(wall_seconds) FROM points WHERE sim_status = 'finished'");
  q.step();
  return q.real(0);
}

std::map<std::string, int> Store::preset_escalations() {
  auto q = db_.prepare(std::string("SELECT ") + kScenePreset +
                       " || ' -> ' || preset, COUNT(*) FROM points WHERE preset IS NOT " +
                       kScenePreset + " GROUP BY 1 ORDER BY 1");
  std::map<std::string, int> out;
  while (q.step()) out[q.text(0)] = static_cast<int>(q.integer(1));
  return out;
}

std::map<std::string, Store::RunLengths> Store::run_lengths() {
  auto q = db_.prepare(
      "SELECT ended_by, COUNT(*), TOTAL(t_reached), TOTAL(sim_end) FROM points "
      "WHERE state = 'finished' AND ended_by IS NOT NULL GROUP BY ended_by");
  std::map<std::string, RunLengths> out;
  while (q.step()) out[q.text(0)] = {static_cast<int>(q.integer(1)), *q.real(2), *q.real(3)};
  return out;
}

std::vector<FailedPoint> Store::failures() {
  auto q = db_.prepare(
      "SELECT point_id, axes_json, attempts, reason FROM points WHERE state = 'failed' "
      "ORDER BY ordinal");
  std::vector<FailedPoint> out;
  while (q.step()) out.push_back({q.text(0), q.text(1), static_cast<int>(q.integer(2)), q.text(3)});
  return out;
}

int Store::failures_not_ill_posed() {
  auto q = db_.prepare(
      "SELECT COUNT(*) FROM points WHERE state = 'failed' AND COALESCE(sim_status, '') != ?1");
  q.bind_all(kIllPosed);
  q.step();
  return static_cast<int>(q.integer(0));
}

std::optional<std::vector<std::string>> Store::sweep_summary() {
  auto q = db_.prepare("SELECT name, source_path, runs_dir FROM sweep");
  if (!q.step()) return std::nullopt;
  return std::vector<std::string>{q.text(0), q.text(1), q.text(2)};
}

std::optional<json> Store::sweep_document() {
  auto q = db_.prepare("SELECT sweep_json FROM sweep");
  if (!q.step()) return std::nullopt;
  return json::parse(q.text(0));
}

std::map<PointState, int> Store::counts() {
  std::map<PointState, int> out;
  auto q = db_.prepare("SELECT state, COUNT(*) FROM points GROUP BY state");
  while (q.step()) out[point_state_from_string(q.text(0))] = static_cast<int>(q.integer(1));
  return out;
}

void Store::update(const std::string& id, const Fields& fields) {
  std::string sql = "UPDATE points SET updated_at = ?1";
  for (std::size_t i = 0; i < fields.size(); ++i)
    sql += std::string(", ") + fields[i].first + " = ?" + std::to_string(i + 3);
  sql += " WHERE point_id = ?2";
  db_.transaction([&] {
    auto q = db_.prepare(sql);
    q.bind(1, utc_now()).bind(2, id);
    for (std::size_t i = 0; i < fields.size(); ++i)
      q.bind(static_cast<int>(i + 3), fields[i].second);
    q.run();
    if (db_.changes() != 1) throw DbError("no point " + id);
  });
}

void Store::update(const std::string& id, PointState state, const Fields& fields) {
  Fields all = fields;
  all.insert(all.begin(), {"state", to_string(state)});
  update(id, all);
}

std::map<std::string, int> Store::finished_engine_versions() {
  std::map<std::string, int> out;
  auto q = db_.prepare(
      "SELECT engine_version, COUNT(*) FROM points WHERE sim_status = 'finished' "
      "AND engine_version IS NOT NULL GROUP BY engine_version");
  while (q.step()) out[q.text(0)] = static_cast<int>(q.integer(1));
  return out;
}

void Store::claim_orchestrator(const std::string& command, int workers, const std::string& engine) {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  db_.transaction([&] {
    db_.prepare(
           "INSERT OR REPLACE INTO orchestrator (id, pid, host, command, workers, engine_version, "
           "started_at, stopped_at) VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, NULL)")
        .bind_all(static_cast<long long>(getpid()), std::string(host), command, workers, engine,
                  utc_now())
        .run();
  });
}

void Store::release_orchestrator() {
  db_.transaction([&] {
    db_.prepare("UPDATE orchestrator SET pid = NULL, stopped_at = ?1").bind_all(utc_now()).run();
  });
}

namespace {
Value json_value(const json& obj, const char* key) {
  if (!obj.is_object() || !obj.contains(key)) return {};
  const auto& v = obj[key];
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return {};
  return v.dump();
}
}  // namespace

Fields analysis_fields(const json& a) {
  const json metrics = a.value("metrics", json::object());
  const Value version = json_value(a, "classifier_version");
  return {
      {"classifier_version",
       std::holds_alternative<double>(version) ? Value{a["classifier_version"].dump()} : version},
      {"motility_class", json_value(a, "motility_class")},
      {"margin", json_value(a, "margin")},
      {"shape", json_value(a, "shape")},
      {"rd_pattern", json_value(a, "rd_pattern")},
      {"rd_period", json_value(a, "rd_period")},
      {"mean_speed", json_value(metrics, "mean_speed")},
      {"net_displacement", json_value(metrics, "net_displacement")},
      {"mean_elongation", json_value(metrics, "mean_elongation")},
      {"mean_polarity", json_value(metrics, "mean_polarity")},
      {"analysis_json", a.dump()}};
}

}  // namespace amoeba::sweep
