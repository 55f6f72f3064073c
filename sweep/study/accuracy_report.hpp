#pragma once
// The accuracy study's report: per ladder, every rung's class and measured quantities, their
// errors against the ladder's finest rung and observed orders; the class of each validation
// scene at every rung and the coarsest rung from which it no longer changes; the presets'
// error and cost; cost against N. Figures through the embedded plot script (python3).
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "sweep/study/accuracy_cases.hpp"

namespace amoeba::sweep::accuracy {

struct ReportOptions {
  std::filesystem::path out;  // REPORT.md; figures REPORT.png, REPORT-scaling.png
  std::string engine_version;
  nlohmann::json presets = nlohmann::json::array();   // the preset table, as the engine has it
  std::filesystem::path python = "/usr/bin/python3";  // needs matplotlib
  // The sweep whose cost the preset table projects (bench --project): its name, points and
  // simulated seconds in all; no name, no projection.
  std::string projected_sweep;
  std::size_t projected_points = 0;
  double projected_sim_seconds = 0;
};

// Returns an exit code (0, or 1 when the figures could not be drawn).
int write_report(const Study& study, const std::map<std::string, nlohmann::json>& results,
                 const ReportOptions& options);

}  // namespace amoeba::sweep::accuracy
