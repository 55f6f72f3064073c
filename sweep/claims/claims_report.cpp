#include "sweep/claims/claims_report.hpp"

#include <algorithm>
#include <map>
#include <ostream>

#include <nlohmann/json.hpp>

#include "input/format.hpp"

namespace amoeba::sweep {
namespace {

// A Markdown table cell: a pipe would end the cell, a newline the row.
std::string cell(std::string s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|')
      out += "\\|";
    else if (ch == '\n')
      out += ' ';
    else
      out += ch;
  }
  return out;
}

std::string counted(const ResultTable& data, const std::vector<std::string>& sources) {
  return std::to_string(data.points.size()) + " finished points of " + format_list(sources) +
         (data.duplicates ? "; " + std::to_string(data.duplicates) + " seen twice, counted once"
                          : "") +
         (data.unfinished ? "; " + std::to_string(data.unfinished) + " not finished, not counted"
                          : "");
}

}  // namespace

std::string claims_summary(const std::vector<ClaimResult>& results) {
  std::map<Verdict, int> n;
  for (const auto& r : results) ++n[r.verdict];
  return std::to_string(results.size()) + " claims: " + std::to_string(n[Verdict::holds]) +
         " hold, " + std::to_string(n[Verdict::partly]) + " partly, " +
         std::to_string(n[Verdict::fails]) + " fail, " + std::to_string(n[Verdict::not_covered]) +
         " not covered";
}

void write_claims_report(std::ostream& out, ClaimsFormat format,
                         const std::vector<ClaimResult>& results, const ResultTable& data,
                         const std::vector<std::string>& sources) {
  if (format == ClaimsFormat::json) {
    nlohmann::json doc = {{"summary", claims_summary(results)},
                          {"points", data.points.size()},
                          {"duplicates", data.duplicates},
                          {"unfinished", data.unfinished},
                          {"databases", sources},
                          {"claims", nlohmann::json::array()}};
    for (const auto& r : results)
      doc["claims"].push_back({{"id", r.claim->id},
                               {"section", r.claim->section},
                               {"wording", r.claim->wording},
                               {"where", r.claim->region.describe()},
                               {"verdict", verdict_name(r.verdict)},
                               {"points", r.points},
                               {"evidence", r.evidence},
                               {"note", r.claim->note}});
    out << doc.dump(1) << "\n";
    return;
  }
  if (format == ClaimsFormat::markdown) {
    out << "**" << claims_summary(results) << "** (" << counted(data, sources) << ")\n\n"
        << "| claim | the paper | where | here | verdict |\n|---|---|---|---|---|\n";
    for (const auto& r : results)
      out << "| `" << r.claim->id << "` | " << cell(r.claim->wording) << " | "
          << cell(r.claim->region.describe()) << " | " << cell(r.evidence)
          << (r.claim->note.empty() ? "" : ". " + cell(r.claim->note)) << " | **"
          << verdict_name(r.verdict) << "** |\n";
    return;
  }
  for (const auto& r : results)
    out << verdict_name(r.verdict) << "  " << r.claim->id << "  (" << r.claim->section << ")\n"
        << "    paper: " << r.claim->wording << "\n    where: " << r.claim->region.describe()
        << "\n    here:  " << r.evidence << "\n";
  out << claims_summary(results) << " (" << counted(data, sources) << ")\n";
}

std::string describe_parameter_set(const nlohmann::json& parameters) {
  if (!parameters.is_object() || parameters.empty()) return "the base set";
  std::string out;
  for (auto it = parameters.begin(); it != parameters.end(); ++it)
    out += (out.empty() ? "" : ", ") + it.key().substr(1) + " = " + it.value().dump();
  return out;
}

void write_set_scores(std::ostream& out, ClaimsFormat format, const std::vector<SetScore>& sets,
                      const ResultTable& data, const std::vector<std::string>& sources) {
  const auto holding = [](const SetScore& s) {
    std::vector<std::string> ids;
    for (const auto& r : s.results)
      if (r.verdict == Verdict::holds) ids.push_back(r.claim->id);
    return ids;
  };
  if (format == ClaimsFormat::json) {
    nlohmann::json doc = {
        {"points", data.points.size()}, {"databases", sources}, {"sets", nlohmann::json::array()}};
    for (const auto& s : sets) {
      nlohmann::json verdicts = nlohmann::json::object();
      for (const auto& r : s.results) verdicts[r.claim->id] = verdict_name(r.verdict);
      doc["sets"].push_back({{"parameters", s.parameters},
                             {"points", s.data.points.size()},
                             {"holds", s.count(Verdict::holds)},
                             {"partly", s.count(Verdict::partly)},
                             {"fails", s.count(Verdict::fails)},
                             {"not_covered", s.count(Verdict::not_covered)},
                             {"verdicts", verdicts}});
    }
    out << doc.dump(1) << "\n";
    return;
  }
  if (format == ClaimsFormat::markdown) {
    // The claims every set holds, once; per set only the others it holds.
    std::vector<std::string> common = sets.empty() ? std::vector<std::string>{} : holding(sets[0]);
    for (const auto& s : sets) {
      const auto ids = holding(s);
      std::erase_if(common, [&](const std::string& id) {
        return std::find(ids.begin(), ids.end(), id) == ids.end();
      });
    }
    std::string shared;
    for (const auto& id : common) shared += (shared.empty() ? "`" : ", `") + id + "`";
    out << "**" << sets.size() << " parameter sets**, best first (" << counted(data, sources)
        << ").\n\n"
        << (common.empty()
                ? "No claim holds for every set."
                : "Every set holds " + std::to_string(common.size()) + ": " + shared + ".")
        << "\n\n| rank | parameter set | points | hold | partly | fail | not covered | also "
           "hold |\n|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < sets.size(); ++i) {
      const auto& s = sets[i];
      std::string ids;
      for (const auto& id : holding(s))
        if (std::find(common.begin(), common.end(), id) == common.end())
          ids += (ids.empty() ? "`" : ", `") + id + "`";
      out << "| " << i + 1 << " | " << cell(describe_parameter_set(s.parameters)) << " | "
          << s.data.points.size() << " | " << s.count(Verdict::holds) << " | "
          << s.count(Verdict::partly) << " | " << s.count(Verdict::fails) << " | "
          << s.count(Verdict::not_covered) << " | " << ids << " |\n";
    }
    return;
  }
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const auto& s = sets[i];
    out << i + 1 << ". " << describe_parameter_set(s.parameters) << ": "
        << claims_summary(s.results) << " on " << s.data.points.size() << " points\n";
    const auto ids = holding(s);
    if (!ids.empty()) out << "    hold: " << format_list(ids) << "\n";
  }
  out << sets.size() << " parameter sets (" << counted(data, sources) << ")\n";
}

}  // namespace amoeba::sweep
