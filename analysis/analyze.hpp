#pragma once
// The whole analysis of one run file: window selection, per-snapshot measurements, trajectory,
// RD pattern, motility class and shape.
#include <string>

#include "analysis/result.hpp"
#include "analysis/thresholds.hpp"

namespace amoeba::analysis {

// Throws InputError or h5::Error when the file cannot be analysed.
AnalysisResult analyze_run(const std::string& path, const Thresholds& th = {});

}  // namespace amoeba::analysis
