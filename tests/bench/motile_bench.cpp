// Cost of one step of the full motile scene (engine/scenes/both.json: protrusion and Marangoni
// on, reaction-diffusion-advection, Stokes flow, reinitialisation every 10 steps, co-moving
// box) at N = 48, 64, 128, 256 on the same 24 um box, broken down by effect.
// Counters: ms per step, ns per cell-update, and ms per step of each effect
// (Schedule::timings()).
#include <benchmark/benchmark.h>

#include <fstream>
#include <limits>
#include <string>

#include "amoeba/version.hpp"
#include "scene/scene.hpp"
#include "scene/simulation.hpp"

namespace amoeba {
namespace {

Scene bench_scene(int N, const std::string& model) {
  const std::string dir = std::string(AMOEBA_SOURCE_DIR) + "/engine/scenes";
  std::ifstream in(dir + "/both.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["domain"]["N"] = N;
  j["effects"]["flow"]["model"] = model;
  return load_scene(j, dir);
}

void motile_step(benchmark::State& bench, const std::string& model) {
  const int N = static_cast<int>(bench.range(0));
  Simulation sim(bench_scene(N, model));
  const double inf = std::numeric_limits<double>::infinity();
  for (int n = 0; n < 20; ++n) sim.step(sim.next_dt(inf));  // settle caches and branch history
  const auto before = sim.schedule().timings();
  long steps = 0;
  for (auto _ : bench) {
    sim.step(sim.next_dt(inf));
    ++steps;
  }
  const double cells = static_cast<double>(N) * N;
  bench.counters["ns_per_cell"] =
      benchmark::Counter(static_cast<double>(steps) * cells,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  for (const auto& [effect, tc] : sim.schedule().timings()) {
    const double seconds = tc.first - (before.count(effect) ? before.at(effect).first : 0.0);
    bench.counters[effect + "_ms"] = 1e3 * seconds / static_cast<double>(steps);
  }
}

void BM_MotileStepStokes(benchmark::State& s) {
  motile_step(s, "stokes");
}
void BM_MotileStepTransient(benchmark::State& s) {
  motile_step(s, "transient");
}

BENCHMARK(BM_MotileStepStokes)->Arg(48)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MotileStepTransient)
    ->Arg(48)
    ->Arg(64)
    ->Arg(128)
    ->Arg(256)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace amoeba

BENCHMARK_MAIN();
