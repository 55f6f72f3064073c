#pragma once
// The table of accuracy presets, coarse to fine: plain data, shared by the engine (which
// applies a preset to a scene, scene/preset.hpp) and the sweep (which re-runs a numerically
// unstable point at the next finer preset), so the order is stated once.
#include <optional>
#include <string>
#include <vector>

namespace amoeba {

struct Preset {
  std::string name;
  std::string doc;             // one line: what it is for
  double cells_per_eps;        // eps / h: sets domain.N = L / h (rounded to even)
  const char* integrator;      // time.integrator
  double tolerance;            // time.tolerance
  const char* cytosol_scheme;  // effects.diffusion.scheme (when the scene has diffusion)
  int reinit_every;            // effects.reinit.every (when the scene has reinit)
};

// Every preset, in order of increasing accuracy (the single table the docs and tests read).
const std::vector<Preset>& presets();
std::vector<std::string> preset_names();

// The grid size a preset gives a box of side L for interface width eps.
int preset_grid_size(const Preset& p, double L, double eps);

// The next more accurate preset after `name`; nullopt for the finest or an unknown name.
std::optional<std::string> finer_preset(const std::string& name);

}  // namespace amoeba
