#include "sweep/claims/claims.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "amoeba/sweep_embedded.hpp"
#include "analysis/classify.hpp"
#include "analysis/median.hpp"
#include "analysis/shape.hpp"
#include "input/format.hpp"
#include "input/input_error.hpp"
#include "scene/reader.hpp"

namespace amoeba::sweep {
namespace {

using nlohmann::json;

constexpr double kBoundSlack = 1e-9;  // axis values are decimal ranges: 0.1 * 3 != 0.3

std::string num(double v) {
  return format_number(v, 3);
}

// The values a label of a condition may take (empty: any).
const std::vector<std::string>& label_values(const std::string& field) {
  static const std::vector<std::string> classes = [] {
    auto c = analysis::motility_classes();
    c.insert(c.end(), {analysis::kUndetermined, "ill_posed"});
    return c;
  }();
  static const std::vector<std::string> patterns = {"rotation", "oscillation", "polarisation",
                                                    "none"};
  static const std::vector<std::string> any;
  if (field == "class") return classes;
  if (field == "shape") return analysis::kShapeLabels;
  if (field == "rd_pattern") return patterns;
  return any;
}

// ---- reading -------------------------------------------------------------------------------

std::vector<std::string> string_list(const Reader& r, const std::string& key,
                                     const std::vector<std::string>& allowed) {
  const json& v = r.raw(key);
  if (!v.is_array() || v.empty()) r.fail(key, "must be a non-empty list of strings");
  std::vector<std::string> out;
  for (const auto& item : v) {
    if (!item.is_string()) r.fail(key, "must be a non-empty list of strings, got " + item.dump());
    const auto s = item.get<std::string>();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end())
      r.fail(key, "'" + s + "' is not one of " + format_list(allowed));
    out.push_back(s);
  }
  return out;
}

std::pair<double, double> bounds(const Reader& r, const std::string& key) {
  const auto v = r.numbers(key, 2);
  if (!(v[0] <= v[1])) r.fail(key, "must be [low, high] with low <= high");
  return {v[0], v[1]};
}

ClaimRegion read_region(const Reader& r) {
  ClaimRegion g;
  if (r.has("profile")) g.profiles = string_list(r, "profile", {});
  if (r.has("sweep")) g.sweeps = string_list(r, "sweep", {});
  if (r.has("kC")) g.kC = bounds(r, "kC");
  if (r.has("k_sigma")) g.k_sigma = bounds(r, "k_sigma");
  if (r.has("L")) g.L = bounds(r, "L");
  if (r.has("perturbed")) g.perturbed = r.boolean("perturbed", false);
  r.finish();
  return g;
}

PointCondition read_condition(const Reader& r, const json& object) {
  PointCondition c;
  for (const auto& [key, value] : object.items()) {
    const auto& labels = result_label_fields();
    if (std::find(labels.begin(), labels.end(), key) != labels.end()) {
      c.labels.emplace_back(key, string_list(r, key, label_values(key)));
      continue;
    }
    if (!is_result_number(key))
      r.fail(key, "is neither a label (" + format_list(labels) +
                      ") nor a number (kC, k_sigma, L, rd_period, margin, t_reached, a metric "
                      "such as mean_speed, metrics.NAME, features.NAME)");
    const Reader range = r.object(key);
    const double lo = range.number("min", -HUGE_VAL), hi = range.number("max", HUGE_VAL);
    if (!range.has("min") && !range.has("max")) r.fail(key, "needs min, max or both");
    if (!(lo <= hi)) r.fail(key, "min must be <= max");
    range.finish();
    c.numbers.emplace_back(key, std::make_pair(lo, hi));
  }
  return c;
}

std::string number_name(const Reader& r, const std::string& key) {
  const std::string name = r.string(key);
  if (!is_result_number(name)) r.fail(key, "'" + name + "' is not a number of a point");
  return name;
}

ClaimTest read_test(const Reader& r, bool may_have_region) {
  ClaimTest t;
  if (may_have_region && r.has("where")) t.where = read_region(r.object("where"));
  int kinds = 0;
  for (const char* k : {"fraction", "count", "trend", "compare"}) kinds += r.has(k);
  if (kinds != 1)
    throw InputError(r.path() + ": needs exactly one of fraction, count, trend, compare");
  if (r.has("fraction") || r.has("count")) {
    const std::string key = r.has("fraction") ? "fraction" : "count";
    t.kind = key == "fraction" ? ClaimTest::Kind::fraction : ClaimTest::Kind::count;
    t.condition = read_condition(r.object(key), r.raw(key));
    if (r.has("among")) t.among = read_condition(r.object("among"), r.raw("among"));
  } else if (r.has("trend")) {
    t.kind = ClaimTest::Kind::trend;
    const Reader tr = r.object("trend");
    t.value = number_name(tr, "value");
    t.against = number_name(tr, "against");
    t.sign = tr.choice("sign", {"increasing", "decreasing"}, "") == "increasing" ? 1 : -1;
    if (tr.has("per")) {
      std::vector<std::string> allowed = result_label_fields();
      allowed.insert(allowed.end(), {"kC", "k_sigma", "L"});
      t.per = string_list(tr, "per", allowed);
    }
    tr.finish();
  } else {
    t.kind = ClaimTest::Kind::compare;
    const Reader cr = r.object("compare");
    t.value = number_name(cr, "value");
    t.stat = cr.choice("stat", {"median", "mean"}, "median");
    t.condition = read_condition(cr.object("of"), cr.raw("of"));
    t.other = read_condition(cr.object("than"), cr.raw("than"));
    cr.finish();
  }
  if (r.has("at_least")) t.at_least = r.number("at_least");
  if (r.has("at_most")) t.at_most = r.number("at_most");
  if (!t.at_least && !t.at_most) r.fail("at_least", "a test needs at_least, at_most or both");
  const auto check = [&](const char* key, const std::optional<double>& v) {
    if (!v) return;
    if (t.kind == ClaimTest::Kind::fraction && (*v < 0 || *v > 1))
      r.fail(key, "a fraction lies in [0, 1], got " + num(*v));
    if (t.kind == ClaimTest::Kind::count && (*v < 0 || *v != std::floor(*v)))
      r.fail(key, "a count is a whole number >= 0, got " + num(*v));
    if (t.kind == ClaimTest::Kind::trend && (*v < -1 || *v > 1))
      r.fail(key, "a rank correlation lies in [-1, 1], got " + num(*v));
    if (t.kind == ClaimTest::Kind::compare && !(*v > 0))
      r.fail(key, "a ratio must be > 0, got " + num(*v));
  };
  check("at_least", t.at_least);
  check("at_most", t.at_most);
  r.finish();
  return t;
}

// ---- evaluating ----------------------------------------------------------------------------

bool within(double v, const std::pair<double, double>& b) {
  return v >= b.first - kBoundSlack && v <= b.second + kBoundSlack;
}

bool listed(const std::vector<std::string>& list, const std::string& s) {
  return list.empty() || std::find(list.begin(), list.end(), s) != list.end();
}

bool passes(const ClaimTest& t, double x) {
  return (!t.at_least || x >= *t.at_least - kBoundSlack) &&
         (!t.at_most || x <= *t.at_most + kBoundSlack);
}

std::string needs(const ClaimTest& t) {
  std::string s;
  if (t.at_least) s += ">= " + num(*t.at_least);
  if (t.at_most) s += std::string(s.empty() ? "" : " and ") + "<= " + num(*t.at_most);
  return "needs " + s;
}

std::string of_points(std::size_t k, std::size_t n, const PointCondition& c) {
  const std::string what = c.describe();
  return std::to_string(k) + " of " + std::to_string(n) + " point" + (n == 1 ? "" : "s") +
         (what.empty() ? "" : " " + what);
}

// Spearman's rank correlation (ties take their mean rank); 0 when either side is constant.
double rank_correlation(std::vector<std::pair<double, double>> xy) {
  const auto ranks = [&](auto get) {
    std::vector<std::size_t> order(xy.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](auto a, auto b) { return get(xy[a]) < get(xy[b]); });
    std::vector<double> r(xy.size());
    for (std::size_t i = 0; i < order.size();) {
      std::size_t j = i;
      while (j + 1 < order.size() && get(xy[order[j + 1]]) == get(xy[order[i]])) ++j;
      for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j);
      i = j + 1;
    }
    return r;
  };
  const auto rx = ranks([](const auto& p) { return p.first; });
  const auto ry = ranks([](const auto& p) { return p.second; });
  const double n = static_cast<double>(xy.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < xy.size(); ++i) mx += rx[i] / n, my += ry[i] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < xy.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

std::string group_key(const ResultPoint& p, const std::vector<std::string>& per) {
  std::string key;
  for (const auto& name : per) {
    const auto& labels = result_label_fields();
    const std::string value = std::find(labels.begin(), labels.end(), name) != labels.end()
                                  ? p.label(name)
                                  : num(p.number(name).value_or(NAN));
    key += (key.empty() ? "" : ", ") + name + " " + value;
  }
  return key;
}

struct Outcome {
  bool covered = false, pass = false;
  std::string evidence;
};

Outcome run_test(const ClaimTest& t, const std::vector<const ResultPoint*>& pts) {
  Outcome o;
  switch (t.kind) {
    case ClaimTest::Kind::fraction:
    case ClaimTest::Kind::count: {
      std::size_t k = 0, n = 0;
      for (const auto* p : pts)
        if (t.among.holds(*p)) ++n, k += t.condition.holds(*p);
      const std::string among = t.among.describe();
      o.covered = n > 0;
      if (!o.covered) {
        o.evidence = "no point " + among;
        return o;
      }
      const double x = t.kind == ClaimTest::Kind::count
                           ? static_cast<double>(k)
                           : static_cast<double>(k) / static_cast<double>(n);
      o.pass = passes(t, x);
      o.evidence =
          (among.empty() ? "" : "of the points " + among + ": ") + of_points(k, n, t.condition);
      if (t.kind == ClaimTest::Kind::fraction)
        o.evidence += " (" + num(x) + ", " + needs(t) + ")";
      else
        o.evidence += " (" + needs(t) + ")";
      return o;
    }
    case ClaimTest::Kind::trend: {
      std::map<std::string, std::vector<std::pair<double, double>>> groups;
      for (const auto* p : pts) {
        const auto x = p->number(t.against), y = p->number(t.value);
        if (x && y) groups[group_key(*p, t.per)].emplace_back(*x, *y);
      }
      std::vector<std::string> parts;
      bool all = true;
      for (auto& [key, xy] : groups) {
        std::set<double> distinct;
        for (const auto& [x, y] : xy) distinct.insert(x);
        if (distinct.size() < 3) continue;  // two values of the axis make no trend
        const double rho = rank_correlation(xy);
        all = all && passes(t, t.sign * rho);
        parts.push_back(num(rho) + " over " + std::to_string(xy.size()) + " points" +
                        (key.empty() ? "" : " (" + key + ")"));
      }
      o.covered = !parts.empty();
      o.pass = o.covered && all;
      o.evidence = o.covered ? "rank correlation of " + t.value + " with " + t.against + ": " +
                                   format_list(parts, "; ") + " (" +
                                   (t.sign > 0 ? "increasing" : "decreasing") + ": sign x rho " +
                                   needs(t) + (groups.size() > 1 ? " in every group" : "") + ")"
                             : "fewer than 3 values of " + t.against + " with " + t.value;
      return o;
    }
    case ClaimTest::Kind::compare: {
      std::vector<double> a, b;
      for (const auto* p : pts)
        if (const auto v = p->number(t.value)) {
          if (t.condition.holds(*p)) a.push_back(*v);
          if (t.other.holds(*p)) b.push_back(*v);
        }
      const auto side = [&](const std::vector<double>& v, const PointCondition& c) {
        const std::string what = c.describe();
        return t.stat + " " + t.value + " " + (v.empty() ? "-" : num(statistic(v, t.stat))) +
               " over " + std::to_string(v.size()) + " point" + (v.size() == 1 ? "" : "s") +
               (what.empty() ? "" : " " + what);
      };
      o.evidence = side(a, t.condition) + " against " + side(b, t.other);
      o.covered = !a.empty() && !b.empty();
      if (!o.covered) return o;
      const double sa = statistic(a, t.stat), sb = statistic(b, t.stat);
      if (!(sb > 0) || !(sa >= 0)) {
        o.covered = false;
        o.evidence += " (no ratio of these signs)";
        return o;
      }
      o.pass = passes(t, sa / sb);
      o.evidence += ": ratio " + num(sa / sb) + " (" + needs(t) + ")";
      return o;
    }
  }
  return o;
}

std::vector<const ResultPoint*> select(const ClaimRegion& g, const ResultTable& data) {
  std::vector<const ResultPoint*> out;
  for (const auto& p : data.points)
    if (g.contains(p)) out.push_back(&p);
  return out;
}

}  // namespace

bool ClaimRegion::contains(const ResultPoint& p) const {
  return listed(profiles, p.profile) && listed(sweeps, p.sweep) && (!kC || within(p.kC, *kC)) &&
         (!k_sigma || within(p.k_sigma, *k_sigma)) && (!L || within(p.L, *L)) &&
         (!perturbed || *perturbed == p.perturbed);
}

bool PointCondition::holds(const ResultPoint& p) const {
  for (const auto& [field, values] : labels)
    if (!listed(values, p.label(field))) return false;
  for (const auto& [name, range] : numbers) {
    const auto v = p.number(name);
    if (!v || !within(*v, range)) return false;
  }
  return true;
}

std::string PointCondition::describe() const {
  std::vector<std::string> parts;
  for (const auto& [field, values] : labels)
    parts.push_back(field + " " + format_list(values, " or "));
  for (const auto& [name, r] : numbers) {
    if (std::isfinite(r.first) && std::isfinite(r.second))
      parts.push_back(name + " in [" + num(r.first) + ", " + num(r.second) + "]");
    else if (std::isfinite(r.first))
      parts.push_back(name + " >= " + num(r.first));
    else
      parts.push_back(name + " <= " + num(r.second));
  }
  return parts.empty() ? "" : "with " + format_list(parts, " and ");
}

std::string ClaimRegion::describe() const {
  std::vector<std::string> parts;
  if (!profiles.empty()) parts.push_back(format_list(profiles, " or ") + " start");
  if (!sweeps.empty()) parts.push_back("sweep " + format_list(sweeps, " or "));
  const auto range = [&](const char* name, const std::optional<std::pair<double, double>>& b) {
    if (!b) return;
    parts.push_back(b->first == b->second
                        ? std::string(name) + " " + num(b->first)
                        : std::string(name) + " " + num(b->first) + " to " + num(b->second));
  };
  range("kC", kC);
  range("k_sigma", k_sigma);
  range("L", L);
  if (perturbed) parts.push_back(*perturbed ? "perturbed start" : "unperturbed start");
  return parts.empty() ? "every point" : format_list(parts, ", ");
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::holds:
      return "holds";
    case Verdict::partly:
      return "partly";
    case Verdict::fails:
      return "fails";
    case Verdict::not_covered:
      return "not covered";
  }
  return "";
}

std::vector<Claim> parse_claims(const json& doc, const std::string& origin) {
  const Reader top(doc, origin);
  top.string("source");
  const json& list = top.raw("claims");
  if (!list.is_array() || list.empty()) top.fail("claims", "must be a non-empty list");
  // The diagram the claims are about: a claim without its own kC (k_sigma) bounds applies
  // inside it, so points of a sweep beyond it (and beyond a stretched one) are not the paper's.
  std::optional<std::pair<double, double>> diagram_kC, diagram_k_sigma;
  if (top.has("diagram")) {
    const Reader d = top.object("diagram");
    diagram_kC = bounds(d, "kC");
    diagram_k_sigma = bounds(d, "k_sigma");
    d.finish();
  }
  top.finish();
  std::vector<Claim> claims;
  std::set<std::string> ids;
  static const std::regex id_form("[a-z0-9][a-z0-9-]*");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Reader r(list[i], origin + ".claims[" + std::to_string(i) + "]");
    Claim c;
    c.id = r.string("id");
    if (!std::regex_match(c.id, id_form)) r.fail("id", "must be lower-case letters, digits, '-'");
    if (!ids.insert(c.id).second) r.fail("id", "'" + c.id + "' is used twice");
    c.section = r.string("section");
    c.wording = r.string("wording");
    c.note = r.string("note", "");
    if (r.has("where")) c.region = read_region(r.object("where"));
    if (!c.region.kC) c.region.kC = diagram_kC;
    if (!c.region.k_sigma) c.region.k_sigma = diagram_k_sigma;
    c.test = read_test(r.object("test"), false);
    if (r.has("partly")) c.partly = read_test(r.object("partly"), true);
    r.finish();
    claims.push_back(std::move(c));
  }
  return claims;
}

std::vector<ClaimResult> evaluate_claims(const std::vector<Claim>& claims,
                                         const ResultTable& data) {
  std::vector<ClaimResult> out;
  for (const auto& c : claims) {
    ClaimResult r;
    r.claim = &c;
    const auto pts = select(c.region, data);
    r.points = pts.size();
    if (pts.empty()) {
      r.verdict = Verdict::not_covered;
      r.evidence = "no finished point in the claim's region";
      out.push_back(std::move(r));
      continue;
    }
    const Outcome main = run_test(c.test, pts);
    r.evidence = main.evidence;
    if (!main.covered) {
      r.verdict = Verdict::not_covered;
    } else if (main.pass) {
      r.verdict = Verdict::holds;
    } else {
      r.verdict = Verdict::fails;
      if (c.partly) {
        const auto weak_pts = c.partly->where ? select(*c.partly->where, data) : pts;
        const Outcome weak = weak_pts.empty() ? Outcome{} : run_test(*c.partly, weak_pts);
        r.evidence += "; weaker form: " +
                      (weak_pts.empty() ? "no finished point in its region" : weak.evidence);
        if (weak.covered && weak.pass) r.verdict = Verdict::partly;
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

double statistic(std::vector<double> v, const std::string& stat) {
  if (stat == "mean") {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  }
  return analysis::median(std::move(v));
}

const char* paper_claims_text() {
  return kPaperClaims;
}

namespace {

void scale_bounds(std::optional<std::pair<double, double>>& b, double f) {
  if (b) b = std::make_pair(b->first * f, b->second * f);
}

void scale_region(ClaimRegion& g, double kC, double k_sigma) {
  scale_bounds(g.kC, kC);
  scale_bounds(g.k_sigma, k_sigma);
}

void scale_condition(PointCondition& c, double kC, double k_sigma) {
  for (auto& [name, b] : c.numbers) {
    const double f = name == "kC" ? kC : name == "k_sigma" ? k_sigma : 1.0;
    // An open side (+-HUGE_VAL) stays open; a negative bound keeps its order (f > 0).
    b = {b.first * f, b.second * f};
  }
}

void scale_test(ClaimTest& t, double kC, double k_sigma) {
  if (t.where) scale_region(*t.where, kC, k_sigma);
  for (PointCondition* c : {&t.among, &t.condition, &t.other}) scale_condition(*c, kC, k_sigma);
}

}  // namespace

void scale_diagram(std::vector<Claim>& claims, double kC_scale, double k_sigma_scale) {
  if (!(kC_scale > 0) || !(k_sigma_scale > 0) || !std::isfinite(kC_scale) ||
      !std::isfinite(k_sigma_scale))
    throw InputError("diagram scale: kC and k_sigma scales must be finite numbers > 0");
  for (auto& c : claims) {
    scale_region(c.region, kC_scale, k_sigma_scale);
    scale_test(c.test, kC_scale, k_sigma_scale);
    if (c.partly) scale_test(*c.partly, kC_scale, k_sigma_scale);
  }
}

int SetScore::count(Verdict v) const {
  return static_cast<int>(std::count_if(results.begin(), results.end(),
                                        [v](const ClaimResult& r) { return r.verdict == v; }));
}

std::vector<SetScore> score_parameter_sets(const std::vector<Claim>& claims,
                                           const ResultTable& data) {
  std::vector<SetScore> sets;
  std::map<std::string, std::size_t> index;  // canonical dump -> position in sets
  for (const auto& p : data.points) {
    const auto [it, fresh] = index.emplace(p.parameters.dump(), sets.size());
    if (fresh) {
      SetScore s;
      s.parameters = p.parameters;
      s.data.sweeps = data.sweeps;
      s.data.session = data.session;
      sets.push_back(std::move(s));
    }
    sets[it->second].data.points.push_back(p);
  }
  for (auto& s : sets) s.results = evaluate_claims(claims, s.data);
  std::stable_sort(sets.begin(), sets.end(), [](const SetScore& a, const SetScore& b) {
    const int ha = a.count(Verdict::holds), hb = b.count(Verdict::holds);
    return ha != hb ? ha > hb : a.count(Verdict::partly) > b.count(Verdict::partly);
  });
  return sets;
}

}  // namespace amoeba::sweep
