// Initial phi (tanh profile around r0(theta)) and species (uniform levels times the confinement
// weight, or the last snapshot of an earlier run), either with a seeded perturbation.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/periodic.hpp"
#include "io/snapshot.hpp"
#include "scene/simulation.hpp"

namespace amoeba {
namespace {

// splitmix64: a fixed, documented generator, so a seed means the same field on every platform.
double uniform_pm1(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
}

void set_phi(const Scene& scene, State& state) {
  const Grid& g = state.grid;
  const double width = scene.eps / 3.0;
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double dx = min_image(g.x(ix) - scene.cell.center[0], g.L);
      const double dy = min_image(g.y(iy) - scene.cell.center[1], g.L);
      const double theta = std::atan2(dy, dx);
      double r0 = 1.0;
      for (const auto& m : scene.cell.modes) r0 += m.amplitude * std::cos(m.m * (theta - m.phase));
      r0 *= scene.cell.R0;
      state.phi.at(ix, iy) = 0.5 * (1.0 - std::tanh((std::hypot(dx, dy) - r0) / width));
    }
  state.phi_changed();
}

// Multiplies the perturbed species by 1 + A cos(m (theta - angle)) + noise u, u uniform in
// [-1, 1] from the scene's seed, one draw per cell in row order.
void perturb(const Scene& scene, State& state) {
  const Grid& g = state.grid;
  std::uint64_t rng = scene.seed;
  const Perturbation& p = scene.initial.perturbation;
  Field& c = state.C[p.species];
  for (int iy = 0; iy < g.N; ++iy)
    for (int ix = 0; ix < g.N; ++ix) {
      const double dx = min_image(g.x(ix) - scene.cell.center[0], g.L);
      const double dy = min_image(g.y(iy) - scene.cell.center[1], g.L);
      const double theta = std::atan2(dy, dx);
      const double factor =
          1.0 + p.amplitude * std::cos(p.mode * (theta - p.angle)) + p.noise * uniform_pm1(rng);
      c.at(ix, iy) *= factor;
    }
}

void set_uniform_species(const Scene& scene, State& state) {
  const Grid& g = state.grid;
  const InitialState& init = scene.initial;
  for (int k = 0; k < kSpecies; ++k) {
    const Field& w = state.geometry.weight(kSpeciesConfinement[k]);
    for (std::size_t i = 0; i < g.size(); ++i) state.C[k][i] = init.level[k] * w[i];
  }
  perturb(scene, state);
}

// A stored pattern perturbed by seed, its species total kept exactly (the profile's protein
// numbers are part of what it is); no perturbation leaves the pattern bit for bit.
void perturb_keeping_total(const Scene& scene, State& state) {
  const Perturbation& p = scene.initial.perturbation;
  if (p.amplitude == 0 && p.noise == 0) return;
  Field& c = state.C[p.species];
  double before = 0, after = 0;
  for (std::size_t i = 0; i < c.size(); ++i) before += c[i];
  perturb(scene, state);
  for (std::size_t i = 0; i < c.size(); ++i) after += c[i];
  if (after > 0)
    for (std::size_t i = 0; i < c.size(); ++i) c[i] *= before / after;
}

// A source field sampled at a point given relative to the source cell's centre; zero beyond
// the source box (the far field, where every field is at its floor).
double sample(const std::vector<double>& f, int n, double L, double dx, double dy) {
  if (std::abs(dx) > 0.5 * L || std::abs(dy) > 0.5 * L) return 0.0;
  return sample_periodic(f, n, L, 0.5 * L + dx, 0.5 * L + dy);
}

// The last snapshot of a run file (or profile). On the same grid the fields are copied bit for
// bit; on another grid they are resampled about the cell centre (the source cell is taken at its
// box centre, as preliminary scenes place it) and every species is rescaled to keep the source
// total exactly, so a profile brings its protein numbers to any resolution.
void set_species_from_file(const Scene& scene, State& state) {
  const StoredSnapshot stored = read_last_snapshot(scene.initial.file);
  const int n = stored.N;
  const double L = stored.L;
  const Grid& g = state.grid;
  const bool same_grid = n == g.N && L == g.L;
  auto load = [&](const std::vector<double>& values, bool is_phi, Field& into) {
    if (same_grid) {
      std::copy(values.begin(), values.end(), into.data());
      return;
    }
    double source_total = 0, total = 0;
    for (double v : values) source_total += v * (L / n) * (L / n);
    for (int iy = 0; iy < g.N; ++iy)
      for (int ix = 0; ix < g.N; ++ix) {
        const double dx = min_image(g.x(ix) - scene.cell.center[0], g.L);
        const double dy = min_image(g.y(iy) - scene.cell.center[1], g.L);
        into.at(ix, iy) = sample(values, n, L, dx, dy);
        total += into.at(ix, iy) * g.cell_area();
      }
    if (!is_phi && total > 0)
      for (std::size_t i = 0; i < into.size(); ++i) into[i] *= source_total / total;
  };
  if (scene.initial.use_phi) {
    load(stored.phi, true, state.phi);
    state.phi_changed();
  }
  for (int k = 0; k < kSpecies; ++k) load(stored.C[k], false, state.C[k]);
}

}  // namespace

void set_initial_state(const Scene& scene, State& state) {
  set_phi(scene, state);
  if (scene.initial.kind == InitialState::Kind::uniform)
    set_uniform_species(scene, state);
  else {
    set_species_from_file(scene, state);
    perturb_keeping_total(scene, state);
  }
  for (int k = 0; k < kSpecies; ++k)
    for (std::size_t i = 0; i < state.C[k].size(); ++i) state.C[k][i] *= scene.initial.scale[k];
}

}  // namespace amoeba
