#pragma once
// A scene: everything one run needs, validated. Physical parameters live in their blocks
// (species, reactions, mechanics); which effects run, and their numerical options, live in
// `effects`. load_scene() fills every default into `resolved`, the JSON a run stores and a sweep
// hashes.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/reaction_kinetics.hpp"
#include "core/species.hpp"
#include "io/snapshot_layout.hpp"

namespace amoeba {

struct FourierMode {
  int m = 0;
  double amplitude = 0;  // relative to R0: r0(theta) = R0 (1 + sum A_m cos(m (theta - phase_m)))
  double phase = 0;
};

struct CellShape {
  double R0 = 5;
  std::array<double, 2> center{0, 0};
  std::vector<FourierMode> modes;
};

// Ranges and defaults of every value below are declared once, in scene/scene_schema.cpp.
struct Mechanics {
  double sigma0 = 0;   // base cortical tension
  double k_sigma = 0;  // sigma = sigma0 + k_sigma a
  double kC = 0;       // protrusion kC a n
  double alpha = 0;    // area constraint -alpha (A - A0) n
  double A0 = 0;       // target area; 0 means the initial area
  double beta = 0;     // drag -beta v
  double nu = 0;       // kinematic viscosity
  double rho = 0;      // density
};

struct Perturbation {
  int species = kActivator;
  int mode = 1;          // cos(mode (theta - angle))
  double amplitude = 0;  // relative
  double angle = 0;      // radians
  double noise = 0;      // relative, uniform in [-noise, noise], seeded
};

struct InitialState {
  enum class Kind { uniform, file } kind = Kind::uniform;
  // uniform: C_i = level_i * w_i (w the species' confinement weight), then the perturbation.
  std::array<double, kSpecies> level{};
  Perturbation perturbation;
  // file: the last snapshot of an earlier run (or a profile) supplies the species, and phi
  // too when use_phi is set.
  std::string file;
  bool use_phi = false;
  // Multiplies every species on load (protein totals as a sweep axis).
  std::array<double, kSpecies> scale{1, 1, 1, 1};
};

// A run that would need more steps than this is refused at load time (about a day of wall time
// at N = 64): for a fixed dt by the scene loader, for a chosen one by the simulation.
inline constexpr double kMaxSteps = 1e8;

struct TimePolicy {
  // forward_euler: the paper's scheme, every term explicit (reactions too).
  // imex: the stiff reaction losses implicit with the cytosolic diffusion, the rest explicit,
  //       dt from an error estimate (scene/integrator.hpp).
  enum class Integrator { forward_euler, imex } integrator = Integrator::forward_euler;
  double end = 0;
  std::optional<double> dt;  // fixed dt; absent: from the stability limits (and the error)
  double safety = 0;         // fraction of the smallest stability limit
  double tolerance = 0;      // imex: relative local error per step that sets dt
  double dt_max = 0;         // imex: largest step the error controller may take, s
  // A step the policy wants below this is a run that cannot finish: stopped by name.
  double dt_min = 0;
};

struct OutputPolicy {
  double snapshot_interval = 0;
  double series_interval = 0;
  double checkpoint_interval = 0;
  SnapshotLayout snapshots;  // output.fields, output.precision
};

struct Scene {
  Grid grid;
  double eps = 1;
  CellShape cell;
  std::array<double, kSpecies> D{};
  Reactions reactions;
  Mechanics mechanics;
  InitialState initial;
  TimePolicy time;
  OutputPolicy output;
  std::uint64_t seed = 1;
  nlohmann::json effects;   // effect name -> options (validated by the effect itself)
  nlohmann::json resolved;  // the whole scene with every default filled in
};

// Validates `json` (path prefix "scene") and throws InputError naming key and rule.
// `base_dir` resolves relative file paths.
Scene load_scene(const nlohmann::json& json, const std::string& base_dir);
Scene load_scene_file(const std::string& path);

}  // namespace amoeba
