#pragma once
// Reading results out of a sweep database. Column names are checked against a fixed list and
// filter values are bound as parameters, so nothing the user types becomes SQL.
#include <iosfwd>
#include <string>
#include <vector>

#include "sweep/store/sqlite.hpp"

namespace amoeba::sweep {

struct Filter {
  std::string column;
  std::string value;  // compared with =; SQLite converts it for numeric columns
};

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<Value>> rows;
};

const std::vector<std::string>& queryable_columns();  // every column of `points`
const std::vector<std::string>& default_columns();    // the ones worth reading by eye

// "KEY=VALUE" -> Filter; throws InputError naming the argument if KEY is not a column.
Filter parse_filter(const std::string& text);
// Throws InputError if a column is not queryable.
Table select_points(Database& db, const std::vector<std::string>& columns,
                    const std::vector<Filter>& filters);

// The view class_frequencies (schemas/sweep.sql): per cell of replicates and outcome, its
// count and fraction; ordered by cell, most frequent first. Empty for a database without it.
Table class_frequencies(Database& db);

// A cell as text: NULL empty, numbers in the shortest round-trip form, or with `significant`
// digits when that is > 0 (for reading by eye).
std::string value_text(const Value& v, int significant = 0);

void write_csv(std::ostream& out, const Table& t);
void write_json(std::ostream& out, const Table& t);  // array of objects; *_json columns parsed

}  // namespace amoeba::sweep
