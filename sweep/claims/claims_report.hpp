#pragma once
// The verdicts of `amoeba claims` as text (a terminal), Markdown (results/REPRODUCTION.md) or
// JSON (a program).
#include <iosfwd>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep/claims/claims.hpp"

namespace amoeba::sweep {

enum class ClaimsFormat { text, markdown, json };

// `sources`: the databases read, named as the user gave them.
void write_claims_report(std::ostream& out, ClaimsFormat format,
                         const std::vector<ClaimResult>& results, const ResultTable& data,
                         const std::vector<std::string>& sources);

// The parameter sets' scores (amoeba claims --per-set), best first: per set its points and
// how many claims hold, hold partly, fail or are not covered, and the ids of those that hold.
void write_set_scores(std::ostream& out, ClaimsFormat format, const std::vector<SetScore>& sets,
                      const ResultTable& data, const std::vector<std::string>& sources);

// "mechanics/sigma0 = 5, species/a/D = 0.1", or "the base set" for {}.
std::string describe_parameter_set(const nlohmann::json& parameters);

// "31 claims: 12 hold, 5 partly, 8 fail, 6 not covered".
std::string claims_summary(const std::vector<ClaimResult>& results);

}  // namespace amoeba::sweep
