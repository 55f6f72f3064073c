#include "scene/preset_table.hpp"

#include <algorithm>
#include <cmath>

namespace amoeba {

const std::vector<Preset>& presets() {
  static const std::vector<Preset> table{
      {"fast", "quick looks and coarse scans; classes next to a border may differ", 3.0, "imex",
       1e-3, "subcycled_cytosol", 10},
      {"default", "phase diagrams: keeps every validation class, 5 % from accurate", 4.0, "imex",
       1e-3, "subcycled_cytosol", 10},
      {"accurate", "checking a class border or a figure; about 8x the cost of default", 6.0, "imex",
       1e-4, "subcycled_cytosol", 10},
  };
  return table;
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& p : presets()) names.push_back(p.name);
  return names;
}

int preset_grid_size(const Preset& p, double L, double eps) {
  const double cells = L * p.cells_per_eps / eps;
  return std::max(2, 2 * static_cast<int>(std::lround(0.5 * cells)));
}

std::optional<std::string> finer_preset(const std::string& name) {
  const auto& table = presets();
  for (std::size_t i = 0; i + 1 < table.size(); ++i)
    if (table[i].name == name) return table[i + 1].name;
  return std::nullopt;
}

}  // namespace amoeba
