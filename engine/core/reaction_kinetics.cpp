#include "core/reaction_kinetics.hpp"

#include <algorithm>
#include <cmath>

namespace amoeba {

double largest_loss_rate(const Reactions& k, double a, double c, double in, double wm) {
  const double activation = std::abs(substrate_loss_rate(k, a, c, wm));
  return std::max({k.k3, activation, k.k2 * in, k.k2 * a});
}

}  // namespace amoeba
