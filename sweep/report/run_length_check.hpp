#pragma once
// `amoeba run-length-check`: what early stop would have done to a sweep whose runs went to
// their end. Every finished run is looked at (`analyze --until T`, in-process) at each multiple
// of the check interval up to its end, exactly as a task in pieces would look at it (the pieces
// add up bit for bit to the uninterrupted run), and each policy's judge() is applied to those
// looks: where it would have stopped, with which class, against the full-length class.
#include <filesystem>
#include <ostream>
#include <vector>

#include "analysis/run_length.hpp"

namespace amoeba::sweep {

// Policies must share one check_interval (the looks are made once). Writes Markdown. Throws
// InputError on bad arguments, DbError on the database.
void check_run_length(const std::filesystem::path& db,
                      const std::vector<analysis::RunLengthPolicy>& policies, std::ostream& out);

}  // namespace amoeba::sweep
