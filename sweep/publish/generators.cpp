#include "sweep/publish/generators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "analysis/classify.hpp"
#include "analysis/labelled_set.hpp"
#include "analysis/shape.hpp"
#include "input/format.hpp"
#include "input/input_error.hpp"
#include "sweep/claims/claims.hpp"
#include "sweep/claims/claims_report.hpp"
#include "sweep/publish/measured.hpp"

namespace amoeba::sweep {
namespace {

namespace fs = std::filesystem;

std::string num(double v, int digits = 3) {
  return format_number(v, digits);
}

std::string table_path(const std::string& name) {
  return "results/data/" + name + ".json";
}

std::vector<const ResultTable*> tables_of(const GeneratorArgs& a, PublishData& data,
                                          const char* generator) {
  if (a.tables.empty())
    throw InputError(std::string(generator) + ": needs the name of a result table");
  std::vector<const ResultTable*> out;
  for (const auto& t : a.tables) out.push_back(&data.table(t));
  return out;
}

// Every point of the named tables, each scene once.
ResultTable merged(const GeneratorArgs& a, PublishData& data, const char* generator) {
  ResultTable all;
  std::set<std::string> seen;
  for (const auto* t : tables_of(a, data, generator)) {
    for (const auto& p : t->points)
      if (seen.insert(p.point_id).second)
        all.points.push_back(p);
      else
        ++all.duplicates;
    all.unfinished += t->unfinished;
  }
  return all;
}

// Options name labels of a point (class=persistent_runner) or perturbed=true|false.
bool matches(const ResultPoint& p, const std::map<std::string, std::string>& options) {
  for (const auto& [key, value] : options) {
    if (key == "perturbed") {
      if ((value == "true") != p.perturbed) return false;
      continue;
    }
    if (p.label(key) != value) return false;
  }
  return true;
}

// A number option (key=VALUE) of a generator, `fallback` when absent; refused unless `ok`.
double number_option(const GeneratorArgs& a, const char* generator, const char* key,
                     double fallback, bool (*ok)(double), const char* rule) {
  if (!a.options.count(key)) return fallback;
  const std::string& text = a.options.at(key);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !ok(v))
    throw InputError(std::string(generator) + ": " + key + " must be " + rule + ", got '" + text +
                     "'");
  return v;
}

bool positive(double v) {
  return v > 0 && std::isfinite(v);
}

// The paper's claims, for a diagram stretched by the options kC_scale= and k_sigma_scale=.
std::vector<Claim> paper_claims(const GeneratorArgs& a, const char* generator) {
  auto claims = parse_claims(nlohmann::json::parse(paper_claims_text()), "paper-claims");
  scale_diagram(claims, number_option(a, generator, "kC_scale", 1, positive, "a number > 0"),
                number_option(a, generator, "k_sigma_scale", 1, positive, "a number > 0"));
  return claims;
}

// The tables a report names as its sources: `results/data/NAME.json`.
std::vector<std::string> source_names(const GeneratorArgs& a) {
  std::vector<std::string> names;
  for (const auto& t : a.tables) names.push_back("`" + table_path(t) + "`");
  return names;
}

std::string claims(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "claims", {"only", "kC_scale", "k_sigma_scale"});
  const auto claims = paper_claims(a, "claims");
  std::vector<Claim> chosen;
  if (a.options.count("only")) {
    std::stringstream ids(a.options.at("only"));
    for (std::string id; std::getline(ids, id, ',');) {
      const auto it =
          std::find_if(claims.begin(), claims.end(), [&](const Claim& c) { return c.id == id; });
      if (it == claims.end()) throw InputError("claims: no claim '" + id + "'");
      chosen.push_back(*it);
    }
  } else {
    chosen = claims;
  }
  const ResultTable all = merged(a, data, "claims");
  std::ostringstream out;
  write_claims_report(out, ClaimsFormat::markdown, evaluate_claims(chosen, all), all,
                      source_names(a));
  return out.str();
}

// The paper's claims on each table on its own, side by side: which verdicts a change of the
// system moved (a column per table, a summary row first).
std::string verdicts(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "verdicts", {"kC_scale", "k_sigma_scale"});
  const auto claims = paper_claims(a, "verdicts");
  std::vector<std::vector<ClaimResult>> columns;
  for (const auto& t : a.tables) {  // each table on its own, each scene once (as claims does)
    GeneratorArgs one = a;
    one.tables = {t};
    columns.push_back(evaluate_claims(claims, merged(one, data, "verdicts")));
  }
  if (columns.empty()) throw InputError("verdicts: needs the name of a result table");
  std::ostringstream out;
  out << "| claim |";
  for (const auto& t : a.tables) out << " `" << t << "` |";
  out << "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) out << "---|";
  out << "\n| all |";
  for (const auto& c : columns) out << " " << claims_summary(c) << " |";
  out << "\n";
  for (std::size_t k = 0; k < claims.size(); ++k) {
    out << "| `" << claims[k].id << "` |";
    for (const auto& c : columns) out << " " << verdict_name(c[k].verdict) << " |";
    out << "\n";
  }
  return out.str();
}

// The parameter sets of the tables scored by the paper's claims, best first.
std::string sets(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "sets", {"kC_scale", "k_sigma_scale"});
  const ResultTable all = merged(a, data, "sets");
  std::ostringstream out;
  write_set_scores(out, ClaimsFormat::markdown, score_parameter_sets(paper_claims(a, "sets"), all),
                   all, source_names(a));
  return out.str();
}

// Points per start (and perturbation) and class; by=set: per parameter set; of=shape: shapes.
std::string classes(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "classes", {"by", "of"});
  const std::string by = a.options.count("by") ? a.options.at("by") : "start";
  const std::string of = a.options.count("of") ? a.options.at("of") : "class";
  if (by != "start" && by != "set") throw InputError("classes: by must be start or set");
  if (of != "class" && of != "shape") throw InputError("classes: of must be class or shape");
  const ResultTable all = merged(a, data, "classes");
  std::vector<std::string> columns;
  std::map<std::string, std::map<std::string, int>> counts;
  std::vector<std::string> rows;
  for (const auto& p : all.points) {
    const std::string row = by == "set" ? describe_parameter_set(p.parameters)
                                        : p.profile + (p.perturbed ? " (perturbed)" : "");
    const std::string value = of == "shape" ? (p.shape.empty() ? "-" : p.shape) : p.motility_class;
    if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
    if (std::find(columns.begin(), columns.end(), value) == columns.end()) columns.push_back(value);
    ++counts[row][value];
  }
  // The paper's order of the classes (or shapes), then what no rule decided.
  std::vector<std::string> order = analysis::motility_classes();
  order.insert(order.end(), {analysis::kUndetermined, "ill_posed"});
  if (of == "shape") {
    order = analysis::kShapeLabels;
    order.push_back("-");
  }
  const auto rank = [&](const std::string& c) {
    return std::find(order.begin(), order.end(), c) - order.begin();
  };
  std::stable_sort(columns.begin(), columns.end(),
                   [&](const auto& x, const auto& y) { return rank(x) < rank(y); });
  std::ostringstream out;
  out << (by == "set" ? "| parameter set |" : "| start |");
  for (const auto& c : columns) out << " " << c << " |";
  out << " all |\n|---|";
  for (std::size_t i = 0; i <= columns.size(); ++i) out << "---|";
  out << "\n";
  for (const auto& r : rows) {
    int total = 0;
    out << "| " << r << " |";
    for (const auto& c : columns) {
      out << " " << counts[r][c] << " |";
      total += counts[r][c];
    }
    out << " " << total << " |\n";
  }
  return out.str();
}

std::string count(const GeneratorArgs& a, PublishData& data) {
  std::vector<std::string> allowed = result_label_fields();
  allowed.push_back("perturbed");
  check_options(a, "count", allowed);
  const ResultTable all = merged(a, data, "count");
  return std::to_string(std::count_if(all.points.begin(), all.points.end(),
                                      [&](const ResultPoint& p) { return matches(p, a.options); }));
}

// A statistic of one number over the points with the given labels: of=sum|median|mean|min|
// max, scale= multiplies it (1e-6: bytes to MB), digits= significant digits (3).
std::string stat(const GeneratorArgs& a, PublishData& data) {
  if (a.tables.size() < 2) throw InputError("stat: needs a result table and a number's name");
  GeneratorArgs tables = a;
  const std::string value = tables.tables.back();
  tables.tables.pop_back();
  if (!is_result_number(value))
    throw InputError("stat: '" + value + "' is not a number of a point");
  std::map<std::string, std::string> labels;
  std::string of = "sum";
  double scale = 1;
  int digits = 3;
  for (const auto& [key, v] : a.options) {
    if (key == "of") {
      of = v;
      if (of != "sum" && of != "median" && of != "mean" && of != "min" && of != "max")
        throw InputError("stat: of must be sum, median, mean, min or max, got '" + v + "'");
    } else if (key == "scale" || key == "digits") {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (end != v.c_str() + v.size() || !(x > 0))
        throw InputError("stat: " + key + " must be a number > 0, got '" + v + "'");
      if (key == "scale")
        scale = x;
      else
        digits = static_cast<int>(x);
    } else {
      labels[key] = v;
    }
  }
  std::vector<std::string> allowed = result_label_fields();
  allowed.push_back("perturbed");
  check_options({{}, labels}, "stat", allowed);
  std::vector<double> xs;
  for (const auto& p : merged(tables, data, "stat").points)
    if (matches(p, labels))
      if (const auto x = p.number(value)) xs.push_back(*x);
  if (xs.empty()) throw InputError("stat: no point has " + value);
  double r = 0;
  if (of == "median" || of == "mean") {
    r = statistic(xs, of);
  } else if (of == "sum") {
    for (double x : xs) r += x;
  } else {
    r = of == "min" ? *std::min_element(xs.begin(), xs.end())
                    : *std::max_element(xs.begin(), xs.end());
  }
  return num(r * scale, digits);
}

// Two tables of the same points made two ways (e.g. exact and lossy run files), matched by
// start, couplings and box: how many keep class, shape and RD pattern, how far margins and
// metrics move (metrics of magnitude below floor= (1e-3) left out, and every metric of a cell
// at rest, mean speed below 1e-6 um/s: its path is round-off), and the run files' sizes.
std::string compare(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "compare", {"floor"});
  constexpr double kAtRest = 1e-6;  // um/s
  if (a.tables.size() != 2) throw InputError("compare: needs exactly two result tables");
  const double floor = number_option(
      a, "compare", "floor", 1e-3, [](double v) { return v >= 0 && std::isfinite(v); },
      "a number >= 0");
  const ResultTable& x = data.table(a.tables[0]);
  const ResultTable& y = data.table(a.tables[1]);
  const auto key = [](const ResultPoint& p) {
    return p.profile + " " + num(p.kC, 9) + " " + num(p.k_sigma, 9) + " " + num(p.L, 9);
  };
  std::map<std::string, const ResultPoint*> by_key;
  for (const auto& p : y.points) by_key[key(p)] = &p;
  int matched = 0, same = 0, at_rest = 0;
  double margin = 0, metric = 0;
  std::string worst;
  std::vector<double> bytes_x, bytes_y;
  for (const auto& p : x.points) {
    const auto it = by_key.find(key(p));
    if (it == by_key.end()) continue;
    const ResultPoint& q = *it->second;
    ++matched;
    same +=
        p.motility_class == q.motility_class && p.shape == q.shape && p.rd_pattern == q.rd_pattern;
    if (const auto m = p.number("margin"), n = q.number("margin"); m && n)
      margin = std::max(margin, std::abs(*m - *n));
    const bool rests = p.number("mean_speed").value_or(0) < kAtRest ||
                       q.number("mean_speed").value_or(0) < kAtRest;
    at_rest += rests;
    const nlohmann::json metrics =
        rests ? nlohmann::json::object() : p.analysis.value("metrics", nlohmann::json::object());
    for (const auto& [name, v] : metrics.items()) {
      const auto u = p.number(name), w = q.number(name);
      if (!u || !w || std::abs(*u) < floor) continue;
      const double rel = std::abs(*w - *u) / std::abs(*u);
      if (rel > metric) metric = rel, worst = name + " of " + key(p);
    }
    if (const auto b = p.number("run_file_bytes")) bytes_x.push_back(*b);
    if (const auto b = q.number("run_file_bytes")) bytes_y.push_back(*b);
  }
  if (matched == 0) throw InputError("compare: the two tables share no point");
  const auto mb = [](const std::vector<double>& v) {
    if (v.empty()) return std::string("-");
    double total = 0;
    for (double b : v) total += b;
    return num(total / 1e6) + " MB in all, median " + num(statistic(v, "median") / 1e6) +
           " MB a point";
  };
  std::ostringstream out;
  out << "| | " << a.tables[0] << " | " << a.tables[1] << " |\n|---|---|---|\n"
      << "| points matched | " << matched << " | " << matched << " |\n"
      << "| run files | " << mb(bytes_x) << " | " << mb(bytes_y) << " |\n\n"
      << same << " of " << matched
      << " points keep class, shape and RD pattern; margins move by at most " << num(margin, 2)
      << "; metrics of magnitude >= " << num(floor) << " by at most " << num(metric, 2)
      << " relative" << (worst.empty() ? "" : " (" + worst + ")")
      << (at_rest ? "; " + std::to_string(at_rest) +
                        " cells at rest (mean speed < 1e-6 um/s) left "
                        "out of the metrics"
                  : std::string())
      << ".\n";
  return out.str();
}

// The classifier against the committed labelled set (tests/analysis/labelled), per set: what
// `amoeba classifier-check` prints; with readings=yes, only the table of the two readings of
// the stationary definition per group of runs.
std::string labelled_set(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "labelled-set", {"readings"});
  if (!a.tables.empty()) throw InputError("labelled-set: takes no table");
  const auto check =
      analysis::check_labelled_set((data.root() / "tests/analysis/labelled").string());
  if (a.options.count("readings")) {
    if (a.options.at("readings") != "yes") throw InputError("labelled-set: readings: only yes");
    return check.readings_markdown();
  }
  return "Classifier version " + std::string(analysis::kClassifierVersion) + ".\n\n" +
         check.markdown();
}

bool finite(double v) {
  return std::isfinite(v);
}

// The points of the tables at the generator's start (profile=) and couplings (kC=, k_sigma=,
// L=: within 1e-9), each scene once.
std::vector<ResultPoint> points_at(const GeneratorArgs& a, PublishData& data,
                                   const char* generator) {
  check_options(a, generator, {"profile", "kC", "k_sigma", "L"});
  std::vector<std::pair<std::string, double>> at;
  for (const auto& [key, value] : a.options)
    if (key != "profile")
      at.emplace_back(key, number_option(a, generator, key.c_str(), 0, finite, "a number"));
  const auto here = [&](const ResultPoint& p) {
    if (a.options.count("profile") && p.profile != a.options.at("profile")) return false;
    for (const auto& [key, v] : at) {
      const auto n = p.number(key);
      if (!n || std::abs(*n - v) > 1e-9) return false;
    }
    return true;
  };
  std::vector<ResultPoint> found;
  for (auto& p : merged(a, data, generator).points)
    if (here(p)) found.push_back(std::move(p));
  return found;
}

// The class of the one point at the given start and couplings.
std::string point_class(const GeneratorArgs& a, PublishData& data) {
  const auto found = points_at(a, data, "class");
  if (found.size() != 1)
    throw InputError("class: " + std::to_string(found.size()) +
                     " points match (needs exactly one)");
  return found.front().motility_class;
}

// Every point at the given start and couplings, one row each, by parameter set and box: to
// set one corner of several sets and boxes side by side.
std::string points(const GeneratorArgs& a, PublishData& data) {
  auto found = points_at(a, data, "points");
  if (found.empty()) throw InputError("points: no point matches");
  std::stable_sort(found.begin(), found.end(), [](const ResultPoint& x, const ResultPoint& y) {
    return std::tie(x.profile, x.kC, x.k_sigma, x.L) < std::tie(y.profile, y.kC, y.k_sigma, y.L);
  });
  std::ostringstream out;
  out << "| start | kC | k_sigma | L (um) | parameter set | class | margin | shape | mean speed "
         "(um/s) | t reached (s) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  const auto number = [](const ResultPoint& p, const char* name, int digits) {
    const auto v = p.number(name);
    return v ? num(*v, digits) : std::string("-");
  };
  for (const ResultPoint& p : found)
    out << "| " << p.profile << " | " << num(p.kC) << " | " << num(p.k_sigma) << " | " << num(p.L)
        << " | " << describe_parameter_set(p.parameters) << " | " << p.motility_class << " | "
        << number(p, "margin", 2) << " | " << (p.shape.empty() ? "-" : p.shape) << " | "
        << number(p, "mean_speed", 3) << " | " << number(p, "t_reached", 4) << " |\n";
  return out.str();
}

// The RD pattern and period against k_sigma, one column pair per start (the paper's Fig. 5D
// as a table), of the points at the given couplings (kC=, L=, profile=). A start with two points
// at one k_sigma (two boxes or parameter sets) is refused: the options must pick one.
std::string rd_periods(const GeneratorArgs& a, PublishData& data) {
  const auto found = points_at(a, data, "rd-periods");
  if (found.empty()) throw InputError("rd-periods: no point matches");
  std::vector<std::string> starts;
  std::map<double, std::map<std::string, const ResultPoint*>> rows;
  for (const ResultPoint& p : found) {
    if (std::find(starts.begin(), starts.end(), p.profile) == starts.end())
      starts.push_back(p.profile);
    const ResultPoint*& cell = rows[p.k_sigma][p.profile];
    if (cell)
      throw InputError("rd-periods: two points at start " + p.profile + ", k_sigma " +
                       num(p.k_sigma) +
                       " (narrow with kC= or L=, or publish one parameter "
                       "set's table)");
    cell = &p;
  }
  std::sort(starts.begin(), starts.end());
  std::ostringstream out;
  out << "| k_sigma |";
  for (const auto& s : starts) out << " " << s << " start: pattern | period (s) |";
  out << "\n|---|";
  for (std::size_t i = 0; i < starts.size(); ++i) out << "---|---|";
  out << "\n";
  for (const auto& [k_sigma, by_start] : rows) {
    out << "| " << num(k_sigma) << " |";
    for (const auto& s : starts) {
      const auto it = by_start.find(s);
      if (it == by_start.end()) {
        out << " - | - |";
        continue;
      }
      const ResultPoint& p = *it->second;
      const auto period = p.number("rd_period");
      out << " " << (p.rd_pattern.empty() ? "-" : p.rd_pattern) << " | "
          << (period ? num(*period, 3) : std::string("-")) << " |";
    }
    out << "\n";
  }
  return out.str();
}

// Seconds since the epoch of an ISO 8601 UTC time ("2026-12-18T04:50:47Z"); -1 if not one.
double epoch_seconds(const std::string& iso) {
  std::tm tm{};
  std::istringstream in(iso);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  if (in.fail()) return -1;
  return static_cast<double>(timegm(&tm));
}

// The wall time of the sweep's last session and its workers: "3m30s on 2 workers".
std::string session(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "session", {});
  if (a.tables.size() != 1) throw InputError("session: needs exactly one result table");
  const auto& s = data.table(a.tables.front()).session;
  // A reclassify analyses and simulates nothing: its minutes are not what the sweep cost, and
  // the database keeps only its last session, so the simulating one is gone.
  if (s.command == "reclassify")
    throw InputError("session: " + table_path(a.tables.front()) +
                     " was last reclassified; its simulating session is not recorded (quote "
                     "the summed run time, stat wall_seconds of=sum)");
  const double t0 = epoch_seconds(s.started_at), t1 = epoch_seconds(s.stopped_at);
  if (t0 < 0 || t1 < t0)
    throw InputError("session: " + table_path(a.tables.front()) + " records no finished session");
  return format_duration(t1 - t0) + " on " + std::to_string(s.workers) + " worker" +
         (s.workers == 1 ? "" : "s");
}

// v(L) = v_inf + c / L^2 through the two largest boxes: the periodic images of a cell that
// pushes the fluid with a net force add a uniform flow F / (2 beta L^2) (core/flow_solver.hpp,
// tested there); the screened rest falls as exp(-L / 4.5 um) and is gone by the larger boxes.
// Two boxes define any such curve, so a third of the same class must show the convergence:
// the differences shrinking with one sign.
struct Limit {
  bool fitted = false;
  double value = 0;
  std::string no_fit;  // why not, when not fitted
};

Limit extrapolate(const std::vector<std::pair<double, double>>& Lv) {
  Limit out;
  out.no_fit = "no fit: fewer than 3 boxes of its class";
  if (Lv.size() < 3) return out;
  const double v0 = Lv[Lv.size() - 3].second;
  const auto [L1, v1] = Lv[Lv.size() - 2];
  const auto [L2, v2] = Lv[Lv.size() - 1];
  const double d1 = v0 - v1, d2 = v1 - v2;
  out.no_fit = "no fit: not converging monotonically";
  if (!(d1 * d2 > 0) || !(std::abs(d2) < std::abs(d1))) return out;
  out.value = v2 - d2 * L1 * L1 / (L2 * L2 - L1 * L1);
  // A speed's limit is a speed: a fit that says otherwise is no convergence seen.
  out.fitted = out.value > 0;
  if (!out.fitted) out.no_fit = "no fit: the 1 / L^2 limit is not a speed";
  return out;
}

// Classes and runner speeds against the box at fixed h; the smallest box whose classes equal
// those of the box twice as large and whose runner speeds lie within `tolerance` of the limit.
std::string box_ladder(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "box-ladder", {"tolerance"});
  const double tolerance = number_option(
      a, "box-ladder", "tolerance", 0.05, [](double v) { return v > 0 && v < 1; },
      "a number in (0, 1)");
  const ResultTable all = merged(a, data, "box-ladder");
  std::set<double> Ls;
  struct Key {
    std::string profile;
    double kC, k_sigma;
    bool operator<(const Key& o) const {
      return std::tie(profile, kC, k_sigma) < std::tie(o.profile, o.kC, o.k_sigma);
    }
  };
  std::map<Key, std::map<double, const ResultPoint*>> groups;
  for (const auto& p : all.points) {
    Ls.insert(p.L);
    groups[{p.profile, p.kC, p.k_sigma}][p.L] = &p;
  }
  std::ostringstream out;
  out << "| start | kC | k_sigma |";
  for (double L : Ls) out << " L = " << num(L) << " um |";
  out << " speed limit (um/s) |\n|---|---|---|";
  for (std::size_t i = 0; i <= Ls.size(); ++i) out << "---|";
  out << "\n";
  // Per box: does every group keep its class at 2 L (or is 2 L missing), are the runners'
  // speeds within the tolerance of their limit?
  std::map<double, bool> speed_ok;
  std::map<double, int> compared, differ, missing;  // points with 2 L, of them differing, without
  for (double L : Ls) speed_ok[L] = true;
  for (const auto& [key, byL] : groups) {
    // The limit of the motion the largest box shows: a box whose run is of another class moves
    // otherwise (a zig-zag is slower than a straight run), so its speed is not a finite-size
    // error of this one.
    const ResultPoint* largest = byL.rbegin()->second;
    const std::string& motion = largest->motility_class;
    std::vector<std::pair<double, double>> speeds;
    for (const auto& [L, p] : byL)
      if (const auto v = p->number("mean_speed"); v && p->motility_class == motion)
        speeds.emplace_back(L, *v);
    const Limit limit = extrapolate(speeds);
    const bool runner = motion != "stationary" && motion != "ill_posed";
    out << "| " << key.profile << " | " << num(key.kC) << " | " << num(key.k_sigma) << " |";
    for (double L : Ls) {
      const auto it = byL.find(L);
      if (it == byL.end()) {
        out << " - |";
        continue;
      }
      const ResultPoint& p = *it->second;
      const auto v = p.number("mean_speed");
      out << " " << p.motility_class << ", " << (v ? num(*v) : "-");
      const bool same_motion = p.motility_class == motion;
      if (runner && limit.fitted && v && same_motion)
        out << " (" << (*v >= limit.value ? "+" : "") << num(100 * (*v / limit.value - 1), 2)
            << " %)";
      out << " |";
      const auto twice = byL.find(2 * L);
      if (twice != byL.end()) {
        ++compared[L];
        differ[L] += twice->second->motility_class != p.motility_class;
      } else {
        ++missing[L];
      }
      if (runner &&
          (!same_motion || !limit.fitted || !v || std::abs(*v / limit.value - 1) > tolerance))
        speed_ok[L] = false;
    }
    out << " "
        << (runner ? (limit.fitted ? num(limit.value) : limit.no_fit) : std::string("stationary"))
        << " |\n";
  }
  out << "\nPer box (classes against the box twice as large; runner speeds within "
      << num(100 * tolerance) << " % of their limit):\n\n";
  const double* chosen = nullptr;
  for (const double& L : Ls) {
    out << "- L = " << num(L) << " um: ";
    if (compared[L] == 0)
      out << "classes not tested (no point ran in a box of " << num(2 * L) << " um)";
    else
      out << "classes differ from 2 L at " << differ[L] << " of the " << compared[L]
          << " points that ran in both";
    if (missing[L]) out << " (" << missing[L] << " without 2 L)";
    out << "; runner speeds " << (speed_ok[L] ? "within" : "not all within") << " the tolerance\n";
    // Met only when every point of the box was compared with its 2 L.
    if (!chosen && compared[L] > 0 && missing[L] == 0 && differ[L] == 0 && speed_ok[L]) chosen = &L;
  }
  out << "\n"
      << (chosen ? "The smallest box that meets both: L = " + num(*chosen) + " um."
                 : std::string("No box measured meets both."))
      << "\n";
  return out.str();
}

}  // namespace

void check_options(const GeneratorArgs& a, const char* generator,
                   const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : a.options)
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throw InputError(std::string(generator) + ": unknown option '" + key +
                       "' (known: " + format_list(allowed) + ")");
}

const ResultTable& PublishData::table(const std::string& name) {
  auto it = tables_.find(name);
  if (it != tables_.end()) return it->second;
  const fs::path file = root_ / table_path(name);
  if (!fs::exists(file)) throw InputError(table_path(name) + ": no such result table");
  return tables_.emplace(name, load_result_table({file})).first->second;
}

const std::vector<Generator>& generators() {
  static const std::vector<Generator> all = {
      {"claims",
       "the paper's claims and their verdicts on the tables (options only=ID,ID, "
       "kC_scale=, k_sigma_scale=: the diagram stretched)",
       false, claims},
      {"verdicts",
       "the paper's claims on each table apart, one column a table (options kC_scale=, "
       "k_sigma_scale=)",
       false, verdicts},
      {"sets",
       "each parameter set of the tables scored by the paper's claims, best first "
       "(options kC_scale=, k_sigma_scale=)",
       false, sets},
      {"classes", "points per start and class (options by=start|set, of=class|shape)", false,
       classes},
      {"count", "the number of points with the given labels (class=, profile=, perturbed=)", true,
       count},
      {"stat",
       "sum, median, mean, min or max of a number (TABLE NUMBER of=... scale=... "
       "digits=... LABEL=VALUE...)",
       true, stat},
      {"compare",
       "two tables of the same points: classes kept, margins and metrics moved, "
       "run-file sizes (option floor=)",
       false, compare},
      {"labelled-set", "the classifier against tests/analysis/labelled, per set", false,
       labelled_set},
      {"class", "the class of one point (profile=, kC=, k_sigma=, L=)", true, point_class},
      {"points",
       "a row for every point at the given start and couplings (profile=, kC=, "
       "k_sigma=, L=), by parameter set and box",
       false, points},
      {"rd-periods",
       "the RD pattern and period against k_sigma per start, of the points at "
       "the given couplings (kC=, L=, profile=)",
       false, rd_periods},
      {"session", "the wall time and workers of the sweep's last session", true, session},
      {"box-ladder", "classes and runner speeds against the box size (option tolerance=0.05)",
       false, box_ladder},
      {"measured",
       "one cell of a table a bench command wrote (FILE: results/FILE.md; row=, column=: the "
       "row's first cell and the column's header with spaces as _, or #N; table=N; "
       "as a number: scale=, digits=, over=ROW: divided by that row's cell)",
       true, measured_cell},
  };
  return all;
}

const Generator* find_generator(const std::string& name) {
  for (const auto& g : generators())
    if (g.name == name) return &g;
  return nullptr;
}

}  // namespace amoeba::sweep
