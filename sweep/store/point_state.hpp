#pragma once
// A point's state: pending -> running -> analyzing -> finished, or failed; interrupted (caught
// running: it continues from its checkpoint). The code holds the enum; the words exist only in
// the database (column points.state, schemas/sweep.sql), converted by this pair at its edge.
#include <string_view>

namespace amoeba::sweep {

enum class PointState { Pending, Running, Analyzing, Finished, Failed, Interrupted };

// Every state, in the order `amoeba status` lists them.
inline constexpr PointState kPointStates[] = {PointState::Finished,    PointState::Failed,
                                              PointState::Running,     PointState::Analyzing,
                                              PointState::Interrupted, PointState::Pending};

// The word stored in points.state ("pending", ...).
const char* to_string(PointState state);
// The state a stored word names; DbError naming the word if the schema has no such state.
PointState point_state_from_string(std::string_view word);

}  // namespace amoeba::sweep
