#pragma once
// Synthetic run files in the format of schemas/run-file.md, written with the same h5 helpers
// as the engine, so the analysis tests exercise the real reader. A tanh-profile elliptic cell
// is moved along a prescribed trajectory with an activator patch where the test puts it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <unistd.h>

#include "analysis/periodic.hpp"
#include "input/format.hpp"
#include "io/h5.hpp"

namespace amoeba::analysis::synthetic {

inline constexpr double kPi = std::numbers::pi;

struct Box {
  double L = 30;
  int N = 48;
};

struct Cell {
  double radius = 4;  // sqrt(a b): the area is pi radius^2 whatever the aspect
  double aspect = 1;  // a / b
  double eps = 1.5;   // interface width of the tanh profile
};

struct Frame {
  double t = 0;
  Vec2 centre = Vec2::Zero();  // physical, unwrapped
  Vec2 origin = Vec2::Zero();  // box corner of this snapshot
  double body_angle = 0;       // direction of the long axis
  double patch_angle = 0;      // direction of the activator patch seen from the centre
  double patch_strength = 1;   // 0: uniform cortex activator
};

// Flow at a physical point of a snapshot (for the co-moving split); empty: no flow datasets.
using FlowField = std::function<Vec2(const Frame&, const Vec2& offset)>;

// A field given by its value at each cell's offset from `centre` (minimum image).
inline std::vector<double> field(const Box& box, const Vec2& centre_in_box,
                                 const std::function<double(const Vec2&)>& value) {
  std::vector<double> out(static_cast<std::size_t>(box.N) * box.N);
  const double h = box.L / box.N;
  for (int iy = 0; iy < box.N; ++iy)
    for (int ix = 0; ix < box.N; ++ix) {
      const Vec2 x((ix + 0.5) * h, (iy + 0.5) * h);
      out[static_cast<std::size_t>(iy) * box.N + ix] = value(min_image(x - centre_in_box, box.L));
    }
  return out;
}

// phi = (1 - tanh(R (rho - 1) / (eps/3))) / 2 in the ellipse's scaled radius rho: with this
// profile the second moments are exactly those of a sharp ellipse, E = log2(a/b).
inline double ellipse_phi(const Vec2& d, const Cell& cell, double body_angle) {
  const double a = cell.radius * std::sqrt(cell.aspect), b = cell.radius / std::sqrt(cell.aspect);
  const double c = std::cos(body_angle), s = std::sin(body_angle);
  const double u = c * d.x() + s * d.y(), v = -s * d.x() + c * d.y();
  const double rho = std::sqrt(u * u / (a * a) + v * v / (b * b));
  return 0.5 * (1 - std::tanh(cell.radius * (rho - 1) / (cell.eps / 3)));
}

// Cortex activator: the cortex weight times a von Mises patch on a small uniform base.
inline double patch_activator(const Vec2& d, double phi, double patch_angle, double strength) {
  const double theta = std::atan2(d.y(), d.x());
  const double patch = std::exp(4 * (std::cos(theta - patch_angle) - 1));
  return 4 * phi * (1 - phi) * (0.05 + strength * patch);
}

inline Vec2 in_box(const Frame& f, double L) {
  return {wrap(f.centre.x() - f.origin.x(), L), wrap(f.centre.y() - f.origin.y(), L)};
}

// A box that follows the cell in whole cells, as a co-moving engine shifts it.
inline Vec2 co_moving_origin(const Vec2& centre, const Box& box) {
  const double h = box.L / box.N;
  return {h * std::round((centre.x() - box.L / 2) / h),
          h * std::round((centre.y() - box.L / 2) / h)};
}

// A velocity/patch program, integrated finely; one frame per snapshot.
struct Program {
  std::function<Vec2(double)> velocity;
  std::function<double(double)> patch_angle;
  std::function<double(double)> patch_strength;
  double body_angle_offset = 0;  // long axis relative to the motion
};

inline std::vector<Frame> run_program(const Program& p, Vec2 start, bool co_moving, const Box& box,
                                      double snapshot_every, double duration) {
  std::vector<Frame> frames;
  Vec2 x = start;
  const double dt = 0.5;
  for (double t = 0; t <= duration + 1e-9; t += dt) {
    if (std::fmod(t + 1e-9, snapshot_every) < 1e-6) {
      Frame f;
      f.t = t;
      f.centre = x;
      f.origin = co_moving ? co_moving_origin(x, box) : Vec2::Zero();
      const Vec2 v = p.velocity(t);
      f.body_angle = std::atan2(v.y(), v.x()) + p.body_angle_offset;
      f.patch_angle = p.patch_angle(t);
      f.patch_strength = p.patch_strength(t);
      frames.push_back(f);
    }
    x += dt * 0.5 * (p.velocity(t) + p.velocity(t + dt));
  }
  return frames;
}

// How write_run stores the snapshot fields; by default as the engine did up to format 1
// (every field, uncompressed float64).
struct Layout {
  std::vector<std::string> keep;  // empty: every field
  h5::Storage storage;
};

inline void write_run(const std::string& path, const Box& box, const Cell& cell,
                      const std::vector<Frame>& frames, const std::string& status = "finished",
                      const FlowField& flow = {}, const Layout& layout = {}) {
  h5::Handle file = h5::open_file(path, h5::Mode::truncate);
  const hid_t f = file.get();
  const bool old = layout.keep.empty() && layout.storage.deflate == 0 && !layout.storage.float32;
  h5::write_attr(f, "format", std::string(old ? "amoeba-run/1" : "amoeba-run/2"));
  h5::write_attr(f, "engine_version", std::string("synthetic"));
  h5::write_attr(f, "scene", std::string("{}"));
  h5::write_attr(f, "status", status);
  h5::write_attr(f, "stop_reason", std::string(status == "unstable" ? "test: blow-up" : ""));
  {
    h5::Handle grid = h5::require_group(f, "/grid");
    h5::write_attr(grid.get(), "L", box.L);
    h5::write_attr(grid.get(), "N", static_cast<std::int64_t>(box.N));
    h5::write_attr(grid.get(), "h", box.L / box.N);
    h5::write_attr(grid.get(), "eps", cell.eps);
  }
  const auto n = static_cast<hsize_t>(frames.size());
  const auto N = static_cast<hsize_t>(box.N);
  std::vector<double> t, origin;
  for (const Frame& fr : frames) {
    t.push_back(fr.t);
    origin.push_back(fr.origin.x());
    origin.push_back(fr.origin.y());
  }
  // The time series mirrors the snapshots (the analysis reads the snapshots).
  auto column = [&](const std::function<double(const Frame&)>& get) {
    std::vector<double> out;
    for (const Frame& fr : frames) out.push_back(get(fr));
    return out;
  };
  const std::vector<std::pair<std::string, std::function<double(const Frame&)>>> series{
      {"t", [](const Frame& fr) { return fr.t; }},
      {"step", [](const Frame& fr) { return fr.t * 100; }},
      {"dt", [](const Frame&) { return 0.01; }},
      {"area", [&](const Frame&) { return kPi * cell.radius * cell.radius; }},
      {"total_a", [](const Frame&) { return 1.0; }},
      {"total_c", [](const Frame&) { return 1.0; }},
      {"total_s", [](const Frame&) { return 1.0; }},
      {"total_in", [](const Frame&) { return 1.0; }},
      {"polarity_x", [](const Frame& fr) { return fr.patch_strength * std::cos(fr.patch_angle); }},
      {"polarity_y", [](const Frame& fr) { return fr.patch_strength * std::sin(fr.patch_angle); }},
      {"com_x", [](const Frame& fr) { return fr.centre.x(); }},
      {"com_y", [](const Frame& fr) { return fr.centre.y(); }},
      {"vel_x", [](const Frame&) { return 0.0; }},
      {"vel_y", [](const Frame&) { return 0.0; }},
      {"elongation", [&](const Frame&) { return std::log2(cell.aspect); }},
      {"max_v", [](const Frame&) { return 0.0; }},
  };
  for (const auto& [name, get] : series) {
    const std::vector<double> values = column(get);
    h5::write_array(f, "/timeseries/" + name, {n}, values.data());
  }
  h5::write_array(f, "/snapshots/t", {n}, t.data());
  h5::write_array(f, "/snapshots/origin", {n, 2}, origin.data());
  std::vector<std::string> fields{"phi", "a", "c", "s", "in"};
  if (flow) fields.insert(fields.end(), {"vx", "vy", "p"});
  const auto kept = [&](const std::string& name) {
    return layout.keep.empty() ||
           std::find(layout.keep.begin(), layout.keep.end(), name) != layout.keep.end();
  };
  std::vector<std::string> not_kept;
  for (const std::string& name : fields)
    if (kept(name))
      h5::create_rows(f, "/snapshots/" + name, {N, N}, layout.storage);
    else
      not_kept.push_back(name);
  if (!old) {
    h5::Handle snapshots = h5::open_group(f, "/snapshots");
    h5::write_attr(snapshots.get(), "not_kept", format_list(not_kept, " "));
  }
  const auto append = [&](const std::string& name, const std::vector<double>& row) {
    if (kept(name)) h5::append_rows(f, "/snapshots/" + name, 1, row.data());
  };
  for (const Frame& fr : frames) {
    const Vec2 c = in_box(fr, box.L);
    const std::vector<double> phi =
        field(box, c, [&](const Vec2& d) { return ellipse_phi(d, cell, fr.body_angle); });
    const std::vector<double> a = field(box, c, [&](const Vec2& d) {
      return patch_activator(d, ellipse_phi(d, cell, fr.body_angle), fr.patch_angle,
                             fr.patch_strength);
    });
    const std::vector<double> bulk(phi.size(), 0.1);
    append("phi", phi);
    append("a", a);
    for (const char* name : {"c", "s", "in"}) append(name, bulk);
    if (flow) {
      append("vx", field(box, c, [&](const Vec2& d) { return flow(fr, d).x(); }));
      append("vy", field(box, c, [&](const Vec2& d) { return flow(fr, d).y(); }));
      append("p", bulk);
    }
  }
}

// A path under the system temporary directory, one per test and test process.
inline std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("amoeba_analysis_tests_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / (name + ".h5")).string();
}

}  // namespace amoeba::analysis::synthetic
