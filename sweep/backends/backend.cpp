#include "sweep/backends/backend.hpp"

#include <stdexcept>

namespace amoeba::sweep {

const std::vector<const BackendKind*>& backend_kinds() {
  static const std::vector<const BackendKind*> kinds{&local_kind(), &slurm_kind()};
  return kinds;
}

const BackendKind& backend_kind(const std::string& name) {
  for (const BackendKind* k : backend_kinds())
    if (k->name == name) return *k;
  std::string known;
  for (const BackendKind* k : backend_kinds()) known += (known.empty() ? "" : ", ") + k->name;
  throw std::runtime_error("tasks of backend '" + name + "', which this build does not know (" +
                           known + ")");
}

}  // namespace amoeba::sweep
