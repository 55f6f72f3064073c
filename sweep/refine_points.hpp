#pragma once
// `amoeba sweep --refine LEVELS`: the new points adaptive refinement (refine.hpp) asks for,
// from what the database holds. Each group of points that differ only in kC and k_sigma (one
// initial profile, one value of every other axis) is refined on its own lattice. Idempotent:
// called again on the same database it returns only what is still missing, so a killed sweep
// resumes its refinement where it stopped.
#include <vector>

#include "sweep/plan.hpp"
#include "sweep/sqlite.hpp"

namespace amoeba::sweep {

// Throws BadInput unless the plan has kC and k_sigma axes of at least two numbers each.
void check_refinable(const Plan& plan);

std::vector<Point> refinement_points(Database& db, const Plan& plan, int levels);

}  // namespace amoeba::sweep
