#include "sweep/point_id.hpp"

#include <cstdio>

namespace amoeba::sweep {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string point_id(const nlohmann::json& scene) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(scene.dump())));
  return hex;
}

}  // namespace amoeba::sweep
