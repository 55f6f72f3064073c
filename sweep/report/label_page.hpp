#pragma once
// `amoeba report --db X --label -o DIR`: the labelling page. Per finished point, named only by
// its point id (a hash of its scene), its movie, its trajectory with the cell's contours and
// its kymograph, and a form: class (the five, or unsure), shape (the seven, or unsure), a free
// note. No classifier output and no computed number is shown, so that the labeller judges the
// motion unled; the axes (start profile, kC, k_sigma) only with show_axes. Saving posts the
// label to `amoeba labels serve`, which serves this folder and writes the database.
#include "sweep/report/report.hpp"

namespace amoeba::sweep {

// Returns an exit code; throws InputError for a database or folder it cannot use.
int write_label_page(const ReportOptions& options);

}  // namespace amoeba::sweep
