#include "analysis/classifier_series.hpp"

#include <cmath>
#include <string>

#include "analysis/stationary.hpp"
#include "input/input_error.hpp"
#include "io/h5.hpp"

namespace amoeba::analysis {

SeriesFeatures series_features(const ClassifierSeries& s, const Thresholds& th) {
  SeriesFeatures out;
  out.velocity = velocities(s.t, s.centre);
  MotilityFeatures& f = out.motility;
  f.path = path_measures(s.t, s.centre, out.velocity);
  f.turning = turning(s.t, out.velocity);
  f.vacf = vacf(s.t, out.velocity, th.max_lag_fraction);
  out.rd = detect_rd_pattern(s.t, s.patch, th);
  f.pattern = out.rd.features;
  f.time_inside_min = time_inside_min(s.centre, s.cell_radius);
  f.min_phi_on_trajectory = s.min_phi_on_trajectory;
  return out;
}

namespace {

std::vector<double> flat(const std::vector<Vec2>& v) {
  std::vector<double> out;
  out.reserve(2 * v.size());
  for (const Vec2& x : v) {
    out.push_back(x[0]);
    out.push_back(x[1]);
  }
  return out;
}

std::vector<Vec2> pairs(const std::vector<double>& v) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) out.emplace_back(v[i], v[i + 1]);
  return out;
}

bool finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

}  // namespace

void write_classifier_series(const std::string& path, const ClassifierSeries& s,
                             const nlohmann::json& about) {
  h5::Handle file = h5::create_file(path, 0);
  const hid_t f = file.get();
  h5::write_attr(f, "format", std::string(kClassifierSeriesFormat));
  h5::write_attr(f, "cell_radius", s.cell_radius);
  h5::write_attr(f, "min_phi_on_trajectory", s.min_phi_on_trajectory);
  h5::write_attr(f, "about", about.dump());
  const hsize_t n = s.t.size();
  h5::write_array(f, "t", {n}, s.t.data());
  const auto c = flat(s.centre), p = flat(s.patch);
  h5::write_array(f, "centre", {n, 2}, c.data());
  h5::write_array(f, "patch", {n, 2}, p.data());
  if (!s.shape.empty()) {
    std::vector<double> d;
    for (const ShapeDescriptors& x : s.shape)
      d.insert(d.end(),
               {x.elongation, x.solidity, x.rectangularity, x.aspect, x.taper, x.rear_fullness});
    h5::write_array(f, "shape", {s.shape.size(), kShapeColumns.size()}, d.data());
  }
  h5::flush(f);
}

ClassifierSeries read_classifier_series(const std::string& path) {
  h5::Handle file = h5::open_file(path, h5::Mode::read);
  const hid_t f = file.get();
  const std::string format = h5::has_attr(f, "format") ? h5::read_attr_string(f, "format") : "";
  if (format == "amoeba-classifier-series/1")
    throw InputError(
        "format: amoeba-classifier-series/1 has no cell_radius (written before classifier "
        "version 4); write it again with amoeba analyze RUN.h5 --series-out");
  if (format != kClassifierSeriesFormat)
    throw InputError(std::string("format: not ") + kClassifierSeriesFormat);
  for (const char* name : {"t", "centre", "patch"})
    if (!h5::exists(f, name)) throw InputError(std::string("no dataset ") + name);
  ClassifierSeries s;
  s.t = h5::read_all(f, "t");
  const std::size_t n = s.t.size();
  for (const char* name : {"centre", "patch"})
    if (h5::dims(f, name) != std::vector<hsize_t>{n, 2})
      throw InputError(std::string(name) + ": shape is not (n, 2) with n = len(t)");
  const auto c = h5::read_all(f, "centre"), p = h5::read_all(f, "patch");
  if (!finite(s.t) || !finite(c) || !finite(p)) throw InputError("non-finite values");
  if (n < 2) throw InputError("t: fewer than 2 samples");
  for (std::size_t i = 1; i < n; ++i)
    if (!(s.t[i] > s.t[i - 1])) throw InputError("t: not strictly increasing");
  s.centre = pairs(c);
  s.patch = pairs(p);
  if (h5::exists(f, "shape")) {
    const std::size_t m = kShapeColumns.size();
    if (h5::dims(f, "shape") != std::vector<hsize_t>{n, m})
      throw InputError("shape: not (n, 6) with n = len(t)");
    const auto d = h5::read_all(f, "shape");
    if (!finite(d)) throw InputError("shape: non-finite values");
    for (std::size_t i = 0; i < n; ++i)
      s.shape.push_back(
          {d[m * i], d[m * i + 1], d[m * i + 2], d[m * i + 3], d[m * i + 4], d[m * i + 5]});
  }
  if (!h5::has_attr(f, "cell_radius")) throw InputError("cell_radius: missing");
  s.cell_radius = h5::read_attr_double(f, "cell_radius");
  if (!(s.cell_radius > 0) || !std::isfinite(s.cell_radius))
    throw InputError("cell_radius: must be a positive number (um)");
  s.min_phi_on_trajectory = h5::read_attr_double(f, "min_phi_on_trajectory");
  if (!std::isfinite(s.min_phi_on_trajectory))
    throw InputError("min_phi_on_trajectory: not finite");
  return s;
}

}  // namespace amoeba::analysis
