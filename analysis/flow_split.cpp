#include "analysis/flow_split.hpp"

namespace amoeba::analysis {

FlowSplit flow_split(const FieldView& phi, const FieldView& vx, const FieldView& vy,
                     const Vec2& cell_velocity) {
  double cortex_sum = 0, cortex_weight_sum = 0, cytosol_sum = 0;
  long cytosol_cells = 0;
  for (int iy = 0; iy < phi.N; ++iy)
    for (int ix = 0; ix < phi.N; ++ix) {
      const double p = phi.at(ix, iy);
      const double speed = (Vec2(vx.at(ix, iy), vy.at(ix, iy)) - cell_velocity).norm();
      const double w = cortex_weight(p);
      cortex_sum += w * speed;
      cortex_weight_sum += w;
      if (p > 0.5) {
        cytosol_sum += speed;
        ++cytosol_cells;
      }
    }
  FlowSplit out;
  if (cortex_weight_sum > 0) out.cortical = cortex_sum / cortex_weight_sum;
  if (cytosol_cells > 0) out.cytosolic = cytosol_sum / static_cast<double>(cytosol_cells);
  return out;
}

}  // namespace amoeba::analysis
