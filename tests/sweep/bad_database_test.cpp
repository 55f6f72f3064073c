// A --db that is not ours is refused by name with exit 2, one line, and left as it was: a
// missing folder (not created), a file that is not SQLite, an SQLite file of another schema
// or of another schema version.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "helpers.hpp"

namespace {

using namespace sweep_test;
namespace sw = amoeba::sweep;

fs::path valid_sweep(const fs::path& dir) {
  const fs::path file = dir / "ok.json";
  write_text(file, json{{"base", small_scene(1.0)}, {"axes", {{"/species/a/D", {0.07}}}}}.dump());
  return file;
}

void sql(const fs::path& db, const std::string& statements) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(h, statements.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(h);
}

TEST(BadDatabase, MissingFolderIsNamedAndNotCreated) {
  TempDir tmp;
  const fs::path db = tmp.path / "no" / "such" / "dir" / "x.db";
  expect_refused({"sweep", valid_sweep(tmp.path).string(), "--db", db.string(), "--quiet"},
                 tmp.path, "--db: directory '" + db.parent_path().string() + "' does not exist");
  EXPECT_FALSE(fs::exists(tmp.path / "no"));
}

TEST(BadDatabase, ForeignFilesAreRefusedByNameAndLeftUntouched) {
  TempDir tmp;
  const fs::path sweep = valid_sweep(tmp.path);
  const fs::path text = tmp.path / "notes.db", other = tmp.path / "other.db",
                 future = tmp.path / "future.db";
  write_text(text, "these are my notes, not a database\n");
  sql(other, "CREATE TABLE payroll (name TEXT, salary REAL); INSERT INTO payroll VALUES ('x', 1);");
  sql(future,
      "CREATE TABLE schema_version (version INTEGER NOT NULL);"
      "INSERT INTO schema_version VALUES (99);");
  const struct {
    fs::path db;
    std::string message;
  } cases[] = {
      {text, "'" + text.string() + "' is not an SQLite database"},
      {other, "'" + other.string() + "' is an SQLite database but not a sweep database"},
      {future, "'" + future.string() + "' has schema version 99, this build reads versions 1 to 3"},
  };
  for (const auto& c : cases) {
    const std::string before = read_text(c.db);
    expect_refused({"sweep", sweep.string(), "--db", c.db.string(), "--quiet"}, tmp.path,
                   c.message);
    expect_refused({"resume", "--db", c.db.string(), "--quiet"}, tmp.path, c.message);
    expect_refused({"status", "--db", c.db.string()}, tmp.path, c.message);
    EXPECT_EQ(read_text(c.db), before) << c.db << " was modified";
    EXPECT_FALSE(fs::exists(c.db.string() + ".lock")) << "nothing may be written";
    EXPECT_FALSE(fs::exists(tmp.path / (c.db.stem().string() + ".runs")));
  }
}

// A database of an earlier build (schema version 1: no preset column, nor the ended_by and
// t_reached of version 3) is read as it is by the
// readers, without writing to it, and upgraded in place by resume without losing a point.
TEST(BadDatabase, AVersionOneDatabaseIsReadAsItIsAndUpgradedByResume) {
  TempDir tmp;
  json base = small_scene(1.0);
  base["preset"] = "fast";
  base["domain"].erase("N");
  const fs::path sweep = tmp.path / "v1.json";
  write_text(sweep, json{{"base", base}, {"axes", {{"/species/a/D", {0.07, 0.08}}}}}.dump());
  const fs::path db = tmp.path / "old.db";
  ASSERT_EQ(run_amoeba({"sweep", sweep.string(), "--db", db.string(), "--quiet"}, tmp.path).code,
            0);
  sql(db,
      "ALTER TABLE points DROP COLUMN preset; ALTER TABLE points DROP COLUMN ended_by;"
      "ALTER TABLE points DROP COLUMN t_reached; DROP VIEW class_frequencies;"
      "UPDATE schema_version SET version = 1; PRAGMA wal_checkpoint(TRUNCATE);");
  const std::string before = read_text(db);
  const auto query = [&] {
    const auto q = run_amoeba({"query", "--db", db.string(), "--columns",
                               "state,preset,ended_by,t_reached", "--format", "json"},
                              tmp.path);
    EXPECT_EQ(q.code, 0) << q.err;
    const json rows = json::parse(q.out);
    EXPECT_EQ(rows.size(), 2u);
    for (const auto& row : rows) {
      EXPECT_EQ(row["state"], "finished");
      EXPECT_EQ(row["preset"], "fast") << "from the stored scene";
      EXPECT_EQ(row["ended_by"], "end") << "before early stop every run went to its end";
      EXPECT_EQ(row["t_reached"], 1.0);
    }
  };
  query();
  const auto st = run_amoeba({"status", "--db", db.string()}, tmp.path);
  EXPECT_EQ(st.code, 0) << st.err;
  const auto plot = run_amoeba(
      {"plot", "phase-diagram", "--db", db.string(), "-o", (tmp.path / "old.png").string()},
      tmp.path);
  EXPECT_EQ(plot.code, 0) << plot.err;
  EXPECT_EQ(read_text(db), before) << "a reader wrote to the file";
  const auto r = run_amoeba({"resume", "--db", db.string(), "--quiet"}, tmp.path);
  ASSERT_EQ(r.code, 0) << r.err;
  query();
  sw::Store store(db, sw::Database::Mode::ReadOnly);
  auto v = store.db().prepare("SELECT version FROM schema_version");
  ASSERT_TRUE(v.step());
  EXPECT_EQ(v.integer(0), 3);
}

// The commands that only read a sweep refuse a file no sweep has run into (an empty file is
// where `amoeba sweep` would start a new one) and leave it as it is.
TEST(BadDatabase, ReadersRefuseAnEmptyFileByName) {
  TempDir tmp;
  const fs::path db = tmp.path / "empty.db";
  write_text(db, "");
  const std::string says = "--db: '" + db.string() + "' is not a sweep database";
  expect_refused({"status", "--db", db.string()}, tmp.path, says);
  expect_refused({"query", "--db", db.string()}, tmp.path, says);
  expect_refused(
      {"plot", "phase-diagram", "--db", db.string(), "-o", (tmp.path / "x.png").string()}, tmp.path,
      says);
  expect_refused({"report", "--db", db.string(), "-o", (tmp.path / "report").string()}, tmp.path,
                 says);
  EXPECT_EQ(fs::file_size(db), 0u);
  EXPECT_FALSE(fs::exists(tmp.path / "x.png"));
  EXPECT_FALSE(fs::exists(tmp.path / "report"));
  EXPECT_FALSE(fs::exists(db.string() + ".lock"));
}

// The moment between an orchestrator making the schema and committing its plan: the tables
// exist, neither the sweep nor a point does. Readers say there is no sweep yet instead of
// showing an empty one (the plan comes in one transaction, so no reader sees part of it).
TEST(BadDatabase, ReadersRefuseTheSchemaBeforeItsPlanIsCommitted) {
  TempDir tmp;
  const fs::path db = tmp.path / "starting.db";
  { sw::Store made(db, sw::Database::Mode::ReadWrite); }
  const std::string says = "--db: '" + db.string() + "' is not a sweep database";
  expect_refused({"status", "--db", db.string()}, tmp.path, says);
  expect_refused({"query", "--db", db.string()}, tmp.path, says);
  EXPECT_THROW(sw::Store(db, sw::Database::Mode::ReadOnly), sw::NoSweepYet);
}

}  // namespace
