#pragma once
// Named accuracy presets: "preset": "fast" | "default" | "accurate" in a scene chooses the
// numerical settings of a motile run in one word. A preset fills settings the scene leaves out;
// a setting the scene gives explicitly wins. Their error and cost are measured by the accuracy
// study (`amoeba bench accuracy`, results/accuracy-cost.md), which found that `default` keeps
// 13 of its 14 validation classes: a border point needs eps/h = 4.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace amoeba {

struct Preset {
  std::string name;
  std::string doc;            // one line: what it is for
  double cells_per_eps;       // eps / h: sets domain.N = L / h (rounded to even)
  const char* integrator;     // time.integrator
  double tolerance;           // time.tolerance
  const char* cytosol_scheme; // effects.diffusion.scheme (when the scene has diffusion)
  int reinit_every;           // effects.reinit.every (when the scene has reinit)
};

// Every preset, in order of increasing accuracy (the single table the docs and tests read).
const std::vector<Preset>& presets();
std::vector<std::string> preset_names();

// The scene with its preset's settings filled in where the scene leaves them out (unchanged
// without a "preset" key). Throws InputError naming scene.preset for an unknown name.
nlohmann::json apply_preset(const nlohmann::json& scene);

// The grid size a preset gives a box of side L for interface width eps.
int preset_grid_size(const Preset& p, double L, double eps);

}  // namespace amoeba
