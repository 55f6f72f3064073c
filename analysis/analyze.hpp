#pragma once
// The whole analysis of one run file: window selection, per-snapshot measurements, trajectory,
// RD pattern, motility class and shape.
#include <cstddef>
#include <string>

#include "analysis/result.hpp"
#include "analysis/thresholds.hpp"

namespace amoeba::analysis {

// The snapshots a window must hold to be classified; analyze_run refuses a run with fewer.
std::size_t min_snapshots(const Thresholds& th = {});

// The snapshots in the window of a run to `end` s that writes one every `interval` s from
// t = 0: a sweep compares it with min_snapshots() before it simulates anything.
std::size_t window_snapshots(double end, double interval, const Thresholds& th = {});

// Throws InputError or h5::Error when the file cannot be analysed.
AnalysisResult analyze_run(const std::string& path, const Thresholds& th = {});

}  // namespace amoeba::analysis
