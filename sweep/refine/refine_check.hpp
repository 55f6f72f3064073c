#pragma once
// `amoeba refine-check`: does a refined phase diagram place its borders as well as the uniform
// grid of its finest spacing? Probes (points of that uniform grid, run in a sweep of their own)
// are compared with what the refined diagram predicts at them: the class of the smallest cell
// refinement left alone because its corners agree (refine.hpp predict()). A probe that differs
// is a border refinement missed; a probe that is a refinement point is the same scene, so the
// same run.
#include <filesystem>
#include <ostream>

namespace amoeba::sweep {

// Writes Markdown. Throws InputError when levels is outside 1..kMaxRefineLevels, a probe is off the
// lattice of `levels`, in no group of the refined sweep, or differs from its scene in more than kC
// and k_sigma; DbError on a database.
void check_refinement(const std::filesystem::path& refined_db,
                      const std::filesystem::path& probe_db, int levels, std::ostream& out);

}  // namespace amoeba::sweep
