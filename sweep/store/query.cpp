#include "sweep/store/query.hpp"

#include <algorithm>
#include <initializer_list>
#include <ostream>

#include <nlohmann/json.hpp>

#include "input/format.hpp"
#include "sweep/plan/plan.hpp"

namespace amoeba::sweep {

using nlohmann::json;

namespace {

using Columns = std::vector<std::string>;

Columns joined(std::initializer_list<const Columns*> parts) {
  Columns out;
  for (const Columns* p : parts) out.insert(out.end(), p->begin(), p->end());
  return out;
}

// What the analysis of a finished point gives, in the order both lists show it (a function:
// the lists may be asked for during another file's static initialisation).
const Columns& analysis_columns() {
  static const Columns c = {"motility_class",   "margin",          "shape",
                            "rd_pattern",       "rd_period",       "mean_speed",
                            "net_displacement", "mean_elongation", "mean_polarity"};
  return c;
}

}  // namespace

const std::vector<std::string>& queryable_columns() {
  static const Columns head = {"point_id",          "ordinal",      "kC",
                               "k_sigma",           "profile",      "axes_json",
                               "scene_json",        "sim_end",      "preset",
                               "ended_by",          "t_reached",    "state",
                               "attempts",          "run_dir",      "worker_pid",
                               "sim_status",        "exit_code",    "reason",
                               "log_tail",          "wall_seconds", "engine_version",
                               "classifier_version"};
  static const Columns tail = {"analysis_json", "created_at", "updated_at"};
  static const Columns all = joined({&head, &analysis_columns(), &tail});
  return all;
}

const std::vector<std::string>& default_columns() {
  static const Columns head = {"point_id", "kC",    "k_sigma",  "profile",    "axes_json",
                               "preset",   "state", "attempts", "sim_status", "reason"};
  static const Columns tail = {"ended_by", "t_reached", "wall_seconds", "engine_version",
                               "classifier_version"};
  static const Columns cols = joined({&head, &analysis_columns(), &tail});
  return cols;
}

namespace {
void check_column(const std::string& column, const std::string& path) {
  const auto& all = queryable_columns();
  if (std::find(all.begin(), all.end(), column) == all.end())
    throw InputError(path + ": unknown column '" + column + "' (see amoeba query --help)");
}
}  // namespace

Filter parse_filter(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("query.where: '" + text + "' must be KEY=VALUE");
  Filter f{text.substr(0, eq), text.substr(eq + 1)};
  check_column(f.column, "query.where");
  return f;
}

namespace {

Table read_table(Statement& q, const std::vector<std::string>& columns) {
  Table t{columns, {}};
  while (q.step()) {
    std::vector<Value> row;
    for (int c = 0; c < q.columns(); ++c) row.push_back(q.column(c));
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

Table select_points(Database& db, const std::vector<std::string>& columns,
                    const std::vector<Filter>& filters) {
  std::string sql = "SELECT ";
  for (std::size_t i = 0; i < columns.size(); ++i) {
    check_column(columns[i], "query.columns");
    sql += (i ? ", " : "") + columns[i];
  }
  sql += " FROM points";
  for (std::size_t i = 0; i < filters.size(); ++i) {
    check_column(filters[i].column, "query.where");
    sql += (i ? " AND " : " WHERE ") + filters[i].column + " = ?" + std::to_string(i + 1);
  }
  sql += " ORDER BY ordinal";
  auto q = db.prepare(sql);
  for (std::size_t i = 0; i < filters.size(); ++i)
    q.bind(static_cast<int>(i + 1), filters[i].value);
  return read_table(q, columns);
}

Table class_frequencies(Database& db) {
  const std::vector<std::string> columns = {"profile", "kC",   "k_sigma",    "cell_axes",
                                            "outcome", "runs", "replicates", "frequency"};
  if (!db.has("class_frequencies")) return {columns, {}};  // written by a build before the view
  std::string sql = "SELECT ";
  for (std::size_t i = 0; i < columns.size(); ++i) sql += (i ? ", " : "") + columns[i];
  auto q = db.prepare(sql + " FROM class_frequencies ORDER BY cell_axes, runs DESC, outcome");
  return read_table(q, columns);
}

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string value_text(const Value& v, int significant) {
  if (auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (auto* d = std::get_if<double>(&v))
    return significant > 0 ? format_number(*d, significant)
                           : json(*d).dump();  // shortest round-trip form
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  return "";
}

void write_csv(std::ostream& out, const Table& t) {
  for (std::size_t c = 0; c < t.columns.size(); ++c) out << (c ? "," : "") << t.columns[c];
  out << "\n";
  for (const auto& row : t.rows) {
    for (std::size_t c = 0; c < row.size(); ++c)
      out << (c ? "," : "") << csv_field(value_text(row[c]));
    out << "\n";
  }
}

void write_json(std::ostream& out, const Table& t) {
  json rows = json::array();
  for (const auto& row : t.rows) {
    json obj = json::object();
    for (std::size_t c = 0; c < row.size(); ++c) {
      const auto& v = row[c];
      const auto& name = t.columns[c];
      if (auto* i = std::get_if<std::int64_t>(&v))
        obj[name] = *i;
      else if (auto* d = std::get_if<double>(&v))
        obj[name] = *d;
      else if (auto* s = std::get_if<std::string>(&v))
        obj[name] = ends_with(name, "_json") ? json::parse(*s, nullptr, false) : json(*s);
      else
        obj[name] = nullptr;
    }
    rows.push_back(std::move(obj));
  }
  out << rows.dump(1) << "\n";
}

}  // namespace amoeba::sweep
