#include "sweep/store/point_state.hpp"

#include <string>

#include "sweep/store/sqlite.hpp"

namespace amoeba::sweep {

const char* to_string(PointState state) {
  switch (state) {
    case PointState::Pending:
      return "pending";
    case PointState::Running:
      return "running";
    case PointState::Analyzing:
      return "analyzing";
    case PointState::Finished:
      return "finished";
    case PointState::Failed:
      return "failed";
    case PointState::Interrupted:
      return "interrupted";
  }
  return "pending";  // not reached: every enumerator is listed
}

PointState point_state_from_string(std::string_view word) {
  for (const PointState s : kPointStates)
    if (word == to_string(s)) return s;
  throw DbError("points.state: unknown state '" + std::string(word) + "'");
}

}  // namespace amoeba::sweep
