#pragma once
// What the motility classifier reads of a run, and nothing more: per window snapshot the time,
// the unwrapped centre of mass and the cortex patch vector, plus the cell's radius (for the
// stationary rule) and the smallest phi met on the trajectory. A 1000 s run is a few kB of it, so
// real runs can be kept as test data (the labelled set) and the classifier re-run on them without
// the fields.
//
// File format `amoeba-classifier-series/2` (HDF5): attributes format, cell_radius,
// min_phi_on_trajectory and about (JSON text: where the run came from); datasets t (n), centre (n,
// 2), patch (n, 2), and (files written since shapes are checked) shape (n, 6): each snapshot's
// shape descriptors, columns as kShapeColumns, measured on its contour, so the shape rules can be
// re-applied.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "analysis/classify.hpp"
#include "analysis/periodic.hpp"
#include "analysis/rd_pattern.hpp"
#include "analysis/shape.hpp"
#include "analysis/thresholds.hpp"

namespace amoeba::analysis {

inline constexpr const char* kClassifierSeriesFormat = "amoeba-classifier-series/2";
// /1 had no cell_radius (written before classifier version 4): refused by name.

// The columns of the shape dataset, in order.
inline const std::vector<std::string> kShapeColumns{"elongation", "solidity", "rectangularity",
                                                    "aspect",     "taper",    "rear_fullness"};

struct ClassifierSeries {
  std::vector<double> t;                // s, strictly increasing
  std::vector<Vec2> centre;             // um, unwrapped across the periodic box
  std::vector<Vec2> patch;              // first angular mode of the cortex activator
  double cell_radius = 0;               // um: sqrt(area / pi), the area's mean over the series
  double min_phi_on_trajectory = 1;     // over the same snapshots
  std::vector<ShapeDescriptors> shape;  // per snapshot; empty in a file that has none
};

// The features the rules decide on, with the RD pattern and the velocities they came from.
struct SeriesFeatures {
  MotilityFeatures motility;
  RdPattern rd;
  std::vector<Vec2> velocity;
};

// Every feature from the series; min_phi_on_trajectory is copied from it (the analysis
// computes it from the fields with these velocities' trajectory).
SeriesFeatures series_features(const ClassifierSeries& s, const Thresholds& th);

// Throws h5::Error on I/O failure.
void write_classifier_series(const std::string& path, const ClassifierSeries& s,
                             const nlohmann::json& about);
// Throws InputError (or h5::Error) on a file that is not a well-formed series.
ClassifierSeries read_classifier_series(const std::string& path);

}  // namespace amoeba::analysis
