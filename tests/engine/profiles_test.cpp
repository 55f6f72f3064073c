// The stored initial profiles (results/profiles, made by `amoeba profiles make`): each, run
// again on the frozen circle (one rotation period, three oscillation periods: the test budget),
// keeps the pattern it was stored with, judged from the polarity vector of the run itself, and
// conserves the protein totals it was made with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "io/diagnostics.hpp"
#include "io/h5.hpp"
#include "scene/data_dirs.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

using testing::patched;
using testing::scene_from;

struct Stored {
  std::string pattern;
  double period = 0;
  double gtpase = 0, inhibitor = 0;
};

Stored read_profile(const std::string& name) {
  auto file = h5::open_file(profiles_dir() + "/" + name + ".h5", h5::Mode::read);
  return {h5::read_attr_string(file.get(), "pattern"), h5::read_attr_double(file.get(), "period"),
          h5::read_attr_double(file.get(), "total_gtpase"),
          h5::read_attr_double(file.get(), "total_inhibitor")};
}

// The profile's own scene, started from the stored profile instead of the seeded levels.
nlohmann::json profile_scene(const std::string& name, double seconds) {
  std::ifstream in(std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes/profile_" + name + ".json");
  return patched(
      nlohmann::json::parse(in),
      {{"initial",
        {{"levels", nullptr}, {"perturbation", nullptr}, {"scale", nullptr}, {"profile", name}}},
       {"time", {{"end", seconds}}}});
}

struct Trace {
  std::vector<double> t, px, py;
  double gtpase0 = 0, inhibitor0 = 0, gtpase = 0, inhibitor = 0;  // first and last totals
};

// Runs the scene, sampling the polarity vector and the totals every `interval` seconds.
Trace run_trace(const Scene& scene, double interval) {
  Simulation sim(scene);
  auto column = [](const char* name) {
    return std::find(kSeriesColumns.begin(), kSeriesColumns.end(), name) - kSeriesColumns.begin();
  };
  const auto ia = column("total_a"), ic = column("total_c"), is = column("total_s"),
             in = column("total_in"), ix = column("polarity_x"), iy = column("polarity_y");
  DiagnosticsMemory memory;
  Trace tr;
  for (long n = 0;; ++n) {
    const double target = n * interval;
    while (sim.state().t < target - 1e-9) sim.step(sim.next_dt(target));
    const auto row = sample_series(sim.state(), 0, memory);
    tr.t.push_back(sim.state().t);
    tr.px.push_back(row[ix]);
    tr.py.push_back(row[iy]);
    tr.gtpase = row[is] + row[ia] + row[ic];
    tr.inhibitor = row[in] + row[ic];
    if (n == 0) {
      tr.gtpase0 = tr.gtpase;
      tr.inhibitor0 = tr.inhibitor;
    }
    if (target >= scene.time.end - 1e-9) return tr;
  }
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double cv(const std::vector<double>& v) {
  const double m = mean(v);
  double var = 0;
  for (double x : v) var += (x - m) * (x - m);
  return std::sqrt(var / static_cast<double>(v.size())) / std::abs(m);
}

std::vector<double> magnitudes(const Trace& tr) {
  std::vector<double> m;
  for (std::size_t k = 0; k < tr.t.size(); ++k) m.push_back(std::hypot(tr.px[k], tr.py[k]));
  return m;
}

// Per-sample advance of the polarity angle.
std::vector<double> turns(const Trace& tr) {
  std::vector<double> d;
  for (std::size_t k = 1; k < tr.t.size(); ++k)
    d.push_back(std::atan2(tr.px[k - 1] * tr.py[k] - tr.py[k - 1] * tr.px[k],
                           tr.px[k - 1] * tr.px[k] + tr.py[k - 1] * tr.py[k]));
  return d;
}

void expect_conserved(const Trace& tr, const Stored& stored) {
  EXPECT_NEAR(tr.gtpase0 / stored.gtpase, 1.0, 1e-10) << "s + a + c as stored";
  EXPECT_NEAR(tr.inhibitor0 / stored.inhibitor, 1.0, 1e-10) << "in + c as stored";
  EXPECT_NEAR(tr.gtpase / stored.gtpase, 1.0, 1e-10) << "s + a + c after the run";
  EXPECT_NEAR(tr.inhibitor / stored.inhibitor, 1.0, 1e-10) << "in + c after the run";
}

TEST(Profiles, RotationKeepsRotatingAtItsPeriod) {
  const Stored stored = read_profile("rotation");
  ASSERT_EQ(stored.pattern, "rotation");
  ASSERT_GT(stored.period, 0);
  const Trace tr = run_trace(scene_from(profile_scene("rotation", stored.period)), 2.0);
  const auto d = turns(tr);
  double net = 0;
  for (double x : d) net += x;
  const double sign = net > 0 ? 1 : -1;
  const auto forward = std::count_if(d.begin(), d.end(), [&](double x) { return sign * x > 0; });
  EXPECT_GE(double(forward) / double(d.size()), 0.95) << "the patch advances one way";
  const double period = 2 * std::numbers::pi * (tr.t.back() - tr.t.front()) / std::abs(net);
  EXPECT_NEAR(period / stored.period, 1.0, 0.15) << "period " << period << " s";
  EXPECT_LT(cv(magnitudes(tr)), 0.2) << "|P| steady";
  expect_conserved(tr, stored);
}

TEST(Profiles, OscillationFlipsSidesAtItsPeriod) {
  const Stored stored = read_profile("oscillation");
  ASSERT_EQ(stored.pattern, "oscillation");
  ASSERT_GT(stored.period, 0);
  const Trace tr = run_trace(scene_from(profile_scene("oscillation", 3 * stored.period)), 1.0);
  // Flips between opposite sides: sign changes of P along its principal axis.
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    sxx += tr.px[k] * tr.px[k];
    sxy += tr.px[k] * tr.py[k];
    syy += tr.py[k] * tr.py[k];
  }
  const double axis = 0.5 * std::atan2(2 * sxy, sxx - syy);
  std::vector<double> crossings;
  for (std::size_t k = 1; k < tr.t.size(); ++k) {
    const double q0 = tr.px[k - 1] * std::cos(axis) + tr.py[k - 1] * std::sin(axis);
    const double q1 = tr.px[k] * std::cos(axis) + tr.py[k] * std::sin(axis);
    if ((q0 >= 0) != (q1 >= 0))
      crossings.push_back(tr.t[k - 1] + q0 / (q0 - q1) * (tr.t[k] - tr.t[k - 1]));
  }
  ASSERT_GE(crossings.size(), 5u) << "the patch flips sides repeatedly";
  std::vector<double> intervals;
  for (std::size_t k = 1; k < crossings.size(); ++k)
    intervals.push_back(crossings[k] - crossings[k - 1]);
  EXPECT_LT(cv(intervals), 0.3) << "at a steady rhythm";
  EXPECT_NEAR(2 * mean(intervals) / stored.period, 1.0, 0.1) << "period " << 2 * mean(intervals);
  expect_conserved(tr, stored);
}

TEST(Profiles, PolarisationStaysPut) {
  const Stored stored = read_profile("polarisation");
  ASSERT_EQ(stored.pattern, "polarisation");
  const Trace tr = run_trace(scene_from(profile_scene("polarisation", 100)), 5.0);
  double net = 0;
  for (double x : turns(tr)) net += std::abs(x);
  EXPECT_LT(net, 0.05) << "the patch direction is fixed (rad turned in total)";
  const auto m = magnitudes(tr);
  EXPECT_GT(m.front(), 0.2) << "polarised";
  EXPECT_LT(cv(m), 0.03) << "|P| constant";
  expect_conserved(tr, stored);
}

TEST(Profiles, SceneStartsFromTheStoredSnapshotPhiIncluded) {
  auto j = profile_scene("rotation", 1);
  j["initial"]["use_phi"] = true;
  j["cell"]["R0"] = 4.0;  // a different circle: phi must come from the profile, not from R0
  Simulation sim(scene_from(j));
  auto file = h5::open_file(profiles_dir() + "/rotation.h5", h5::Mode::read);
  const auto phi = h5::read_row(file.get(), "/snapshots/phi", 0);
  const auto a = h5::read_row(file.get(), "/snapshots/a", 0);
  for (std::size_t i = 0; i < phi.size(); ++i) {
    ASSERT_EQ(sim.state().phi[i], phi[i]);
    ASSERT_EQ(sim.state().C[kActivator][i], a[i]);
  }
}

TEST(Profiles, MakeRejectsAnUnknownName) {
  const auto r = testing::run_amoeba({"profiles", "make", "--only", "spiral"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("rotation, oscillation or polarisation"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace amoeba
