#pragma once
// Thin RAII layer over the SQLite C API: a connection, prepared statements with bound
// parameters (user input is only ever bound, never pasted into SQL), and transactions.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

struct sqlite3;
struct sqlite3_stmt;

namespace amoeba::sweep {

struct DbError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A value bound to or read from a statement.
using Value = std::variant<std::monostate, std::int64_t, double, std::string>;

class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Binds positional parameters ?1, ?2, ... in order; returns *this for chaining.
  Statement& bind(int index, const Value& v);
  template <typename... Args>
  Statement& bind_all(const Args&... args) {
    int i = 0;
    (bind(++i, to_value(args)), ...);
    return *this;
  }
  bool step();  // true while a row is available
  void run();   // step to completion
  int columns() const;
  Value column(int i) const;
  std::string text(int i) const;  // empty for NULL
  std::optional<double> real(int i) const;
  std::int64_t integer(int i) const;
  bool is_null(int i) const;

 private:
  static Value to_value(const Value& v) { return v; }
  static Value to_value(const std::string& s) { return s; }
  static Value to_value(const char* s) { return std::string(s); }
  static Value to_value(double d) { return d; }
  static Value to_value(int i) { return std::int64_t{i}; }
  static Value to_value(long i) { return std::int64_t{i}; }
  static Value to_value(long long i) { return std::int64_t{i}; }
  template <typename T>
  static Value to_value(const std::optional<T>& o) {
    return o ? to_value(*o) : Value{};
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

class Database {
 public:
  enum class Mode { ReadOnly, ReadWrite };
  Database(const std::filesystem::path& file, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  void exec(const std::string& sql);
  int changes() const;                // rows modified by the last statement
  bool has(const std::string& name);  // a table or view of that name (temporary ones too)
  Statement prepare(const std::string& sql) { return Statement(db_, sql); }

  // Runs fn inside BEGIN IMMEDIATE ... COMMIT; rolls back if fn throws.
  template <typename Fn>
  void transaction(Fn&& fn) {
    exec("BEGIN IMMEDIATE");
    try {
      fn();
    } catch (...) {
      exec("ROLLBACK");
      throw;
    }
    exec("COMMIT");
  }

 private:
  sqlite3* db_ = nullptr;
};

}  // namespace amoeba::sweep
