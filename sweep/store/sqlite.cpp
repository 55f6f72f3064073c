#include "sweep/store/sqlite.hpp"

#include <sqlite3.h>

namespace amoeba::sweep {

namespace {
[[noreturn]] void raise(sqlite3* db, const std::string& what) {
  throw DbError(what + ": " + (db ? sqlite3_errmsg(db) : "out of memory"));
}
}  // namespace

Statement::Statement(sqlite3* db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db, sql.c_str(), static_cast<int>(sql.size()), &stmt_, nullptr) !=
      SQLITE_OK)
    raise(db, "prepare '" + sql + "'");
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement& Statement::bind(int index, const Value& v) {
  int rc = SQLITE_OK;
  if (std::holds_alternative<std::monostate>(v))
    rc = sqlite3_bind_null(stmt_, index);
  else if (auto* i = std::get_if<std::int64_t>(&v))
    rc = sqlite3_bind_int64(stmt_, index, *i);
  else if (auto* d = std::get_if<double>(&v))
    rc = sqlite3_bind_double(stmt_, index, *d);
  else {
    const auto& s = std::get<std::string>(v);
    rc = sqlite3_bind_text(stmt_, index, s.data(), static_cast<int>(s.size()), SQLITE_TRANSIENT);
  }
  if (rc != SQLITE_OK) raise(db_, "bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  raise(db_, "step");
}

void Statement::run() {
  while (step()) {
  }
}

int Statement::columns() const {
  return sqlite3_column_count(stmt_);
}

bool Statement::is_null(int i) const {
  return sqlite3_column_type(stmt_, i) == SQLITE_NULL;
}

Value Statement::column(int i) const {
  switch (sqlite3_column_type(stmt_, i)) {
    case SQLITE_INTEGER:
      return std::int64_t{sqlite3_column_int64(stmt_, i)};
    case SQLITE_FLOAT:
      return sqlite3_column_double(stmt_, i);
    case SQLITE_NULL:
      return {};
    default:
      return text(i);
  }
}

std::string Statement::text(int i) const {
  const auto* p = sqlite3_column_text(stmt_, i);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)))
           : std::string();
}

std::optional<double> Statement::real(int i) const {
  if (is_null(i)) return std::nullopt;
  return sqlite3_column_double(stmt_, i);
}

std::int64_t Statement::integer(int i) const {
  return sqlite3_column_int64(stmt_, i);
}

Database::Database(const std::filesystem::path& file, Mode mode) {
  const int flags =
      mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(file.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    std::string msg = "cannot open database '" + file.string() +
                      "': " + (db_ ? sqlite3_errmsg(db_) : "out of memory");
    sqlite3_close(db_);
    throw DbError(msg);
  }
  // Readers may meet the writer mid-checkpoint: wait instead of failing.
  sqlite3_busy_timeout(db_, 10000);
  if (mode == Mode::ReadWrite) {
    // WAL: readers (status, query) never block the one writer. FULL: a committed state
    // change survives a power cut, so resume after a reboot sees it.
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=FULL");
  }
}

int Database::changes() const {
  return sqlite3_changes(db_);
}

bool Database::has(const std::string& name) {
  auto q = prepare(
      "SELECT count(*) FROM (SELECT name FROM sqlite_master UNION ALL SELECT name FROM "
      "sqlite_temp_master) WHERE name = ?1");
  q.bind(1, name);
  q.step();
  return q.integer(0) > 0;
}

Database::~Database() {
  sqlite3_close(db_);
}

void Database::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw DbError("'" + sql.substr(0, 60) + "': " + msg);
  }
}

}  // namespace amoeba::sweep
