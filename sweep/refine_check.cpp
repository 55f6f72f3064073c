#include "sweep/refine_check.hpp"

#include <cstdio>
#include <map>
#include <string>

#include "sweep/query.hpp"
#include "sweep/refine_points.hpp"

namespace amoeba::sweep {

using nlohmann::json;

namespace {

std::string text_of(const Value& v, const char* none = "-") {
  return std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : none;
}

// The probe's group, by its values (e.g. "rotation"), for the table.
std::string group_label(const json& axes) {
  std::string label;
  const json others = json::parse(refinement_group_key(axes));
  for (const auto& [key, value] : others.items())
    label += (label.empty() ? "" : " ") + (value.is_string() ? value.get<std::string>() : value.dump());
  return label.empty() ? "-" : label;
}

}  // namespace

void check_refinement(const std::filesystem::path& refined_db, const std::filesystem::path& probe_db,
                      int levels, std::ostream& out) {
  if (levels < 1 || levels > kMaxRefineLevels)
    throw BadInput("--refine: must be 1 to " + std::to_string(kMaxRefineLevels));
  Store refined(refined_db, Database::Mode::ReadOnly);
  const RefineLattice lattice = refinement_lattice(refinement_plan(refined), levels);
  const auto groups = refinement_groups(refined.db(), lattice);
  Store probes(probe_db, Database::Mode::ReadOnly, "--probes");
  const Table t = select_points(
      probes.db(), {"point_id", "state", "kC", "k_sigma", "axes_json", "motility_class"}, {});

  char line[512];
  std::string table;
  int unfinished = 0, own = 0, own_same = 0, own_pending = 0, left = 0, agree = 0, waiting = 0;
  std::map<int, int> by_side;  // cells left alone, by side in finest units
  for (const auto& row : t.rows) {
    const double kC = std::holds_alternative<double>(row[2]) ? std::get<double>(row[2]) : -1e300;
    const double ks = std::holds_alternative<double>(row[3]) ? std::get<double>(row[3]) : -1e300;
    std::snprintf(line, sizeof line, "kC %g k_sigma %g", kC, ks);
    const std::string where = line;
    const Node n = lattice.node_of(kC, ks);
    if (n.first < 0 || n.second < 0)
      throw BadInput("--probes: probe " + where + " is not on the lattice of the refined sweep at " +
                     std::to_string(levels) + " level(s)");
    const json axes = json::parse(text_of(row[4], "{}"));
    const auto g = groups.find(refinement_group_key(axes));
    if (g == groups.end())
      throw BadInput("--probes: probe " + where + " (" + group_label(axes) +
                     ") has no group of points in the refined sweep");
    if (refinement_point(g->second, lattice, n).id != text_of(row[0]))
      throw BadInput("--probes: probe " + where + " (" + group_label(axes) +
                     "): its scene differs from the refined sweep's in more than kC and k_sigma");
    const std::string state = text_of(row[1]);
    if (state != "finished" && state != "failed") {
      ++unfinished;
      continue;
    }
    const std::string probe_class = state == "failed" ? "failed" : text_of(row[5]);
    std::string said, from, verdict;
    if (g->second.pending.count(n)) {
      ++own, ++own_pending;
      said = "(not run yet)", from = "refinement point", verdict = "same scene";
    } else {
      const Prediction p = predict(lattice.grid(), g->second.outcome, n);
      said = p.outcome.value_or("-");
      if (p.from == Prediction::From::Evaluated) {
        ++own;
        own_same += said == probe_class;
        from = "refinement point";
        verdict = said == probe_class ? "same run" : "DIFFERS (same scene)";
      } else if (p.from == Prediction::From::AgreeingCell) {
        ++left, ++by_side[p.side];
        agree += said == probe_class;
        std::snprintf(line, sizeof line, "cell of side 1/%d", (1 << levels) / p.side);
        from = p.side == (1 << levels) ? "coarse cell" : line;
        verdict = said == probe_class ? "agrees" : "DIFFERS";
      } else {
        ++waiting;
        from = "split cell, unfinished", verdict = "-";
      }
    }
    std::snprintf(line, sizeof line, "| %s | %g | %g | %s | %s | %s | %s |\n", group_label(axes).c_str(),
                  kC, ks, probe_class.c_str(), said.c_str(), from.c_str(), verdict.c_str());
    table += line;
  }
  const int checked = own + left + waiting;
  out << "# Refinement of " << refined_db.filename().string() << " at " << levels
      << " level(s) against the probes of " << probe_db.filename().string() << "\n\n"
      << checked << " probes";
  if (unfinished) out << " (" << unfinished << " more not finished, left out)";
  out << ": " << own << " are points of the refinement (" << own_same << " finished with the same class, "
      << own_pending << " not finished yet); " << left
      << " lie in cells refinement left alone because their corners agree";
  if (left) {
    out << " (";
    bool first = true;
    for (auto it = by_side.rbegin(); it != by_side.rend(); ++it, first = false)
      out << (first ? "" : ", ") << it->second << " in cells of side "
          << (it->first == (1 << levels) ? std::string("1") : "1/" + std::to_string((1 << levels) / it->first))
          << " of the coarse spacing";
    out << "): **" << agree << " agree, " << left - agree << " differ**";
  }
  if (waiting) out << "; " << waiting << " lie in split cells whose points are not all finished";
  out << ".\n\n| group | kC | k_sigma | probe | refined diagram | from | verdict |\n"
         "|---|---|---|---|---|---|---|\n"
      << table;
}

}  // namespace amoeba::sweep
