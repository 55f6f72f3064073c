#pragma once
// The verdicts of `amoeba claims` as text (a terminal), Markdown (results/REPRODUCTION.md) or
// JSON (a program).
#include <iosfwd>
#include <string>
#include <vector>

#include "sweep/claims/claims.hpp"

namespace amoeba::sweep {

enum class ClaimsFormat { text, markdown, json };

// `sources`: the databases read, named as the user gave them.
void write_claims_report(std::ostream& out, ClaimsFormat format,
                         const std::vector<ClaimResult>& results, const ResultTable& data,
                         const std::vector<std::string>& sources);

// "31 claims: 12 hold, 5 partly, 8 fail, 6 not covered".
std::string claims_summary(const std::vector<ClaimResult>& results);

}  // namespace amoeba::sweep
