#pragma once
// The paper's definition of a stationary cell: the trajectory of the centre "remains entirely
// inside the cell for the whole duration". Two readings of "the cell":
//  - the cell of every snapshot (phi >= 1/2 at each trajectory point in each snapshot, the
//    literal reading; classifier versions 1-3 and 5, reported as min_phi_on_trajectory): a cell
//    that shuttles more than a radius to and fro fails it although it stays in the place it
//    occupies;
//  - the cell's time-mean footprint (versions 4 and 6): each trajectory point lies inside the
//    cell for at least half of the window. The cell is taken as the disc of its area around its
//    centre of mass, so the test needs only the centre series (a stationary cell is nearly
//    round; a runner covers each point of its path for a small fraction of the window). For a
//    shuttle of amplitude A the threshold falls at A = R: the path fits within the cell's
//    outline.
// The paper's own example of an oscillating stationary cell (its cell I, a centre moving on
// "almost a segment") is short enough for either reading, and the paper calls its definition
// "quite arbitrary"; blind labellers split on it, more of them reading the footprint.
#include <vector>

#include "analysis/periodic.hpp"

namespace amoeba::analysis {

// Smallest phi, interpolated at every trajectory point (physical, unwrapped coordinates), in
// the snapshot whose box corner is at `origin`.
double min_phi_on_trajectory(const FieldView& phi, const Vec2& origin,
                             const std::vector<Vec2>& trajectory);

// Over the trajectory's points x_i, the smallest fraction of its samples c_k (equally spaced
// in time) with |c_k - x_i| < cell_radius: 1 for a cell that stays within a radius of
// every point it visits, about 1/2 for a shuttle of amplitude one radius, and near 0 for a
// runner. 1 for an empty trajectory.
double time_inside_min(const std::vector<Vec2>& trajectory, double cell_radius);

}  // namespace amoeba::analysis
