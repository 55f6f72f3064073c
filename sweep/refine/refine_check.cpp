#include "sweep/refine/refine_check.hpp"

#include <map>
#include <string>

#include "input/format.hpp"
#include "sweep/refine/refine_points.hpp"
#include "sweep/store/point_state.hpp"
#include "sweep/store/query.hpp"

namespace amoeba::sweep {

using nlohmann::json;

namespace {

std::string text_of(const Value& v, const char* none = "-") {
  return std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : none;
}

// A cell's side as a fraction of the coarse spacing: "1", "1/2", ...
std::string side_label(int side, int stride) {
  return side == stride ? "1" : "1/" + std::to_string(stride / side);
}

// The probe's group, by its values (e.g. "rotation"), for the table.
std::string group_label(const json& axes) {
  std::string label;
  const json others = json::parse(refinement_group_key(axes));
  for (const auto& [key, value] : others.items())
    label +=
        (label.empty() ? "" : " ") + (value.is_string() ? value.get<std::string>() : value.dump());
  return label.empty() ? "-" : label;
}

std::string plural(int n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

void check_refinement(const std::filesystem::path& refined_db,
                      const std::filesystem::path& probe_db, int levels, std::ostream& out) {
  if (levels < 1 || levels > kMaxRefineLevels)
    throw InputError("--refine: must be 1 to " + std::to_string(kMaxRefineLevels));
  Store refined(refined_db, Database::Mode::ReadOnly);
  const RefineLattice lattice = refinement_lattice(refinement_plan(refined, "--db"), levels);
  const auto groups = refinement_groups(refined.db(), lattice);
  Store probes(probe_db, Database::Mode::ReadOnly, "--probes");
  const Table t = select_points(
      probes.db(), {"point_id", "state", "kC", "k_sigma", "axes_json", "motility_class"}, {});

  std::string table;
  int unfinished = 0, failed = 0, own = 0, own_same = 0, own_pending = 0, left = 0, agree = 0,
      pending = 0, missing = 0, no_answer = 0;
  std::map<int, int> by_side;  // cells left alone, by side in finest units
  for (const auto& row : t.rows) {
    if (!std::holds_alternative<double>(row[2]) || !std::holds_alternative<double>(row[3]))
      throw InputError("--probes: probe " + text_of(row[0]) + " has no kC or no k_sigma");
    const double kC = std::get<double>(row[2]), ks = std::get<double>(row[3]);
    const std::string where = "kC " + format_number(kC) + " k_sigma " + format_number(ks);
    const Node n = lattice.node_of(kC, ks);
    if (n.first < 0 || n.second < 0)
      throw InputError("--probes: probe " + where +
                       " is not on the lattice of the refined sweep at " + std::to_string(levels) +
                       " level(s)");
    const json axes = json::parse(text_of(row[4], "{}"));
    const auto g = groups.find(refinement_group_key(axes));
    if (g == groups.end())
      throw InputError("--probes: probe " + where + " (" + group_label(axes) +
                       ") has no group of points in the refined sweep");
    if (refinement_point(g->second, lattice, n).id != text_of(row[0]))
      throw InputError("--probes: probe " + where + " (" + group_label(axes) +
                       "): its scene differs from the refined sweep's in more than kC and k_sigma");
    // A probe is a class to compare only once it has one; a failed run is no class.
    const PointState state = point_state_from_string(text_of(row[1]));
    if (state == PointState::Failed) {
      ++failed;
      continue;
    }
    if (state != PointState::Finished || !std::holds_alternative<std::string>(row[5])) {
      ++unfinished;
      continue;
    }
    const std::string probe_class = std::get<std::string>(row[5]);
    std::string said = "-", from, verdict = "-";
    if (g->second.pending.count(n)) {
      ++own, ++own_pending;
      said = "(not run yet)", from = "refinement point", verdict = "same scene";
    } else {
      const Prediction p = predict(lattice.grid(), g->second.outcome, g->second.pending, n);
      if (p.outcome == "failed") {
        ++no_answer;
        said = "failed",
        from = p.from == Prediction::From::Evaluated ? "refinement point" : "cell of failed runs";
      } else if (p.from == Prediction::From::Evaluated) {
        ++own;
        own_same += *p.outcome == probe_class;
        said = *p.outcome, from = "refinement point";
        verdict = *p.outcome == probe_class ? "same run" : "DIFFERS (same scene)";
      } else if (p.from == Prediction::From::AgreeingCell) {
        ++left, ++by_side[p.side];
        agree += *p.outcome == probe_class;
        said = *p.outcome;
        from = p.side == lattice.grid().stride()
                   ? "coarse cell"
                   : "cell of side " + side_label(p.side, lattice.grid().stride());
        verdict = *p.outcome == probe_class ? "agrees" : "DIFFERS";
      } else if (p.from == Prediction::From::Pending) {
        ++pending;
        from = "cell with a corner not finished";
      } else {
        ++missing;
        from = "cell with a corner never added";
      }
    }
    table += "| " + group_label(axes) + " | " + format_number(kC) + " | " + format_number(ks) +
             " | " + probe_class + " | " + said + " | " + from + " | " + verdict + " |\n";
  }
  out << "# Refinement of " << refined_db.filename().string() << " at " << levels
      << " level(s) against the probes of " << probe_db.filename().string() << "\n\n"
      << plural(own + left + pending + missing + no_answer, "probe", "probes");
  if (unfinished || failed)
    out << " (left out: " << unfinished << " not finished, " << failed << " failed)";
  out << ": " << own << " are points of the refinement (" << own_same
      << " finished with the same class, " << own - own_same - own_pending << " with another, "
      << own_pending << " not run yet); " << left
      << " lie in cells refinement left alone because their corners agree";
  if (left) {
    out << " (";
    bool first = true;
    for (auto it = by_side.rbegin(); it != by_side.rend(); ++it, first = false)
      out << (first ? "" : ", ") << it->second << " in cells of side "
          << side_label(it->first, lattice.grid().stride()) << " of the coarse spacing";
    out << "): **" << agree << " agree, " << left - agree << " differ**";
  }
  if (pending) out << "; " << pending << " lie in cells with a corner not finished yet";
  if (missing)
    out << "; " << missing
        << " lie in cells with a corner never added (refined to fewer levels than " << levels
        << "?)";
  if (no_answer) out << "; " << no_answer << " lie where the refined diagram has only failed runs";
  out << ".\n\n| group | kC | k_sigma | probe | refined diagram | from | verdict |\n"
         "|---|---|---|---|---|---|---|\n"
      << table;
}

}  // namespace amoeba::sweep
