#pragma once
// The paper's claims as data (schemas/claims.md): each claim the paper's wording, where in the
// diagram it applies and a test on the finished points there; evaluated on sweep databases to
// a verdict with the numbers that decided it.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sweep/store/result_table.hpp"

namespace amoeba::sweep {

// A region of the diagram: every bound inclusive (to 1e-9), an empty list or range = any.
struct ClaimRegion {
  std::vector<std::string> profiles, sweeps;
  std::optional<std::pair<double, double>> kC, k_sigma, L;
  std::optional<bool> perturbed;
  bool contains(const ResultPoint& p) const;
  std::string describe() const;  // "rotation start, kC 0.04 to 0.06", "every point"
};

// What a point must be: labels from lists and numbers in ranges, all of them (none: any point).
struct PointCondition {
  std::vector<std::pair<std::string, std::vector<std::string>>> labels;
  std::vector<std::pair<std::string, std::pair<double, double>>> numbers;
  bool holds(const ResultPoint& p) const;
  std::string describe() const;  // "class persistent_runner", "" for any point
};

struct ClaimTest {
  enum class Kind { fraction, count, trend, compare } kind = Kind::fraction;
  std::optional<ClaimRegion> where;  // replaces the claim's region (a `partly` test's own)
  PointCondition among;              // fraction, count: the points considered (default: all)
  PointCondition condition;          // fraction, count: the points counted; compare: `of`
  PointCondition other;              // compare: `than`
  std::string value, against;        // trend: value against an axis; compare: value
  std::vector<std::string> per;      // trend: groups (labels or numbers) each tested alone
  int sign = 1;                      // trend: +1 increasing, -1 decreasing
  std::string stat = "median";       // compare: median | mean
  std::optional<double> at_least, at_most;
};

enum class Verdict { holds, partly, fails, not_covered };
const char* verdict_name(Verdict v);

struct Claim {
  std::string id, section, wording, note;
  ClaimRegion region;
  ClaimTest test;
  std::optional<ClaimTest> partly;  // a weaker test: when the test fails and this holds
};

struct ClaimResult {
  const Claim* claim = nullptr;
  Verdict verdict = Verdict::not_covered;
  std::size_t points = 0;  // in the claim's region
  std::string evidence;    // the numbers that decided it, in words
};

// Throws InputError naming the key and the rule ("claims[3].test.at_least: ...").
std::vector<Claim> parse_claims(const nlohmann::json& doc, const std::string& origin);

// The claims of a diagram stretched along its axes: every kC bound of every region and
// condition times kC_scale, every k_sigma bound times k_sigma_scale (both > 0). The paper's
// diagram spans kC 0..0.06 and k_sigma -0.05..0.05 for the paper's parameters; with other
// parameters the same phenomena may lie at, say, twice the protrusion (kC_scale 2), and a
// sweep over kC 0..0.12 is then judged as the paper's diagram.
void scale_diagram(std::vector<Claim>& claims, double kC_scale, double k_sigma_scale);
std::vector<ClaimResult> evaluate_claims(const std::vector<Claim>& claims, const ResultTable& data);

// One parameter set's verdicts: the table's points split by ResultPoint::parameters, each part
// evaluated on its own (a search's candidates, scored by how many claims hold).
struct SetScore {
  nlohmann::json parameters;  // {pointer: value}; {} the sweep's base set
  ResultTable data;           // its points
  std::vector<ClaimResult> results;
  int count(Verdict v) const;
};
// Best first: most claims holding, then most holding partly, then first seen.
std::vector<SetScore> score_parameter_sets(const std::vector<Claim>& claims,
                                           const ResultTable& data);

// "median" or "mean" of a non-empty list: the statistic of a comparison, and of published
// numbers (sweep/publish).
double statistic(std::vector<double> v, const std::string& stat);

// The claims file every build carries (sweep/claims/paper-claims.json).
const char* paper_claims_text();

}  // namespace amoeba::sweep
