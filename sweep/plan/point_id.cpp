#include "sweep/plan/point_id.hpp"

#include <cstdio>

namespace amoeba::sweep {

std::string point_id(const nlohmann::json& scene) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(scene.dump())));
  return hex;
}

}  // namespace amoeba::sweep
