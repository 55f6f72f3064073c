// Initial states: a seeded perturbation is reproducible, a run file loaded as the initial state
// keeps its protein totals and its pattern on the same or another grid, and a stored profile
// perturbed by seed (explicit symmetry breaking) keeps its totals and is unchanged without one.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_fixture.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::array<double, kSpecies> totals(const State& s) {
  std::array<double, kSpecies> t{};
  for (int k = 0; k < kSpecies; ++k) t[k] = integral(s.C[k], s.grid);
  return t;
}

double polarity_angle(const State& s) {
  double px = 0, py = 0;
  const Grid& g = s.grid;
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double dx = g.x(ix) - 0.5 * g.L, dy = g.y(iy) - 0.5 * g.L, r = std::hypot(dx, dy);
      if (r > 0) {
        px += s.C[kActivator].at(ix, iy) * dx / r;
        py += s.C[kActivator].at(ix, iy) * dy / r;
      }
    }
  return std::atan2(py, px);
}

TEST(InitialState, SeededNoiseIsReproducibleAndSeedDependent) {
  json j = testing::patched(
      testing::preliminary_scene(),
      {{"domain", {{"N", 32}}}, {"initial", {{"perturbation", {{"noise", 0.2}}}}}});
  Simulation a(testing::scene_from(j)), b(testing::scene_from(j));
  j["seed"] = 2;
  Simulation c(testing::scene_from(j));
  EXPECT_EQ(0, std::memcmp(a.state().C[kActivator].data(), b.state().C[kActivator].data(),
                           a.state().C[kActivator].size() * sizeof(double)));
  EXPECT_NE(0, std::memcmp(a.state().C[kActivator].data(), c.state().C[kActivator].data(),
                           a.state().C[kActivator].size() * sizeof(double)));
}

TEST(InitialState, RunFileLoadsExactlyOnItsGridAndKeepsTotalsAndPatternOnAnother) {
  const fs::path dir = testing::scratch_dir("initial");
  json j = testing::patched(testing::preliminary_scene(),
                            {{"initial", {{"perturbation", {{"angle", 1.0}}}}},
                             {"time", {{"end", 5.0}}},
                             {"output", {{"snapshot_interval", 5.0}}}});
  const auto r = testing::run_amoeba({"run", testing::write_json(dir / "scene.json", j), "--out",
                                      (dir / "source").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string file = (dir / "source" / "run.h5").string();

  json same = j;
  same["initial"] = {{"file", file}};
  Simulation on_same(testing::scene_from(same));
  const auto reference = totals(on_same.state());
  const double angle = polarity_angle(on_same.state());
  EXPECT_NEAR(angle, 1.0, 0.05);

  for (const auto& [N, L] : std::vector<std::pair<int, double>>{{32, 16.0}, {96, 24.0}}) {
    json other = same;
    other["domain"] = {{"L", L}, {"N", N}};
    Simulation sim(testing::scene_from(other));
    const auto t = totals(sim.state());
    for (int k = 0; k < kSpecies; ++k)
      EXPECT_NEAR(t[k] / reference[k], 1.0, 1e-12) << kSpeciesNames[k] << " N=" << N;
    EXPECT_NEAR(polarity_angle(sim.state()), angle, 0.02) << "N=" << N;
  }
  fs::remove_all(dir);
}

// The oscillation profile is mirror-symmetric; a seeded perturbation breaks that symmetry
// reproducibly: same seed, same bits; another seed, another field; totals exact; only the named
// species changes; no perturbation, the stored pattern bit for bit.
TEST(InitialState, ProfileStartsTakeASeededPerturbationAndKeepTheirTotals) {
  json j = testing::patched(testing::preliminary_scene(),
                            {{"domain", {{"L", 16.0}, {"N", 48}}}, {"eps", 1.0}});
  j["initial"] = {{"profile", "oscillation"}};
  Simulation plain(testing::scene_from(j));
  j["initial"]["perturbation"] = {{"noise", 0.01}, {"amplitude", 0.002}, {"mode", 2}};
  Simulation a(testing::scene_from(j)), b(testing::scene_from(j));
  j["seed"] = 99;
  Simulation c(testing::scene_from(j));
  const auto bytes = plain.state().C[kActivator].size() * sizeof(double);
  EXPECT_EQ(0, std::memcmp(a.state().C[kActivator].data(), b.state().C[kActivator].data(), bytes));
  EXPECT_NE(0, std::memcmp(a.state().C[kActivator].data(), c.state().C[kActivator].data(), bytes));
  EXPECT_NE(0,
            std::memcmp(a.state().C[kActivator].data(), plain.state().C[kActivator].data(), bytes));
  for (int k : {kComplex, kSubstrate, kInhibitor})
    EXPECT_EQ(0, std::memcmp(a.state().C[k].data(), plain.state().C[k].data(), bytes))
        << kSpeciesNames[k];
  const auto t0 = totals(plain.state()), t1 = totals(a.state());
  EXPECT_NEAR(t1[kActivator] / t0[kActivator], 1.0, 1e-13);
  // The relative change is of the size asked for, not more.
  double largest = 0;
  for (std::size_t i = 0; i < a.state().C[kActivator].size(); ++i) {
    const double p = plain.state().C[kActivator][i];
    if (p > 1e-6) largest = std::max(largest, std::abs(a.state().C[kActivator][i] / p - 1));
  }
  EXPECT_GT(largest, 0.005);
  EXPECT_LT(largest, 0.013);

  // An explicit zero perturbation is no perturbation.
  j["initial"]["perturbation"] = {{"noise", 0.0}};
  Simulation zero(testing::scene_from(j));
  EXPECT_EQ(
      0, std::memcmp(zero.state().C[kActivator].data(), plain.state().C[kActivator].data(), bytes));
}

}  // namespace
}  // namespace amoeba
