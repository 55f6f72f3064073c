// The registry of effects. Each effect registers itself from its own file (register_effect,
// effects/effect.hpp) with its name, rank, description, options, factory and couplings; this
// file only keeps them in rank order.
//
// The rank is the call order within every stage of the step (and the order of construction, so
// a provider publishes its couplings before the effects that use them). It is part of the
// numerics: `levelset` transports phi before `reinit` restores its profile, `drag` comes before
// the `flow` that takes its term, `flow` before `tension`, whose stability limit depends on the
// flow's inertia and drag, `chemotaxis` before the `reactions` that read its cue; the force
// hooks add in rank order, so a change of ranks changes round-off. tests/engine/registry_test.cpp
// checks these orders, that names and ranks are unique, and that every effect file registers.
#include <algorithm>

#include "effects/effect.hpp"

namespace amoeba {
namespace {

std::vector<EffectEntry>& entries() {
  static std::vector<EffectEntry> registry;  // made on first use: safe from static-init order
  return registry;
}

}  // namespace

bool register_effect(EffectEntry entry) {
  auto block = std::make_shared<Block>(entry.description);
  if (entry.declare) entry.declare(*block);
  entry.block = std::move(block);
  auto& r = entries();
  const auto at = std::upper_bound(r.begin(), r.end(), entry.rank,
                                   [](int rank, const EffectEntry& e) { return rank < e.rank; });
  r.insert(at, std::move(entry));
  return true;
}

const std::vector<EffectEntry>& effect_registry() {
  return entries();
}

const char* describe(Capability c) {
  switch (c) {
    case Capability::velocity:
      return "a velocity";
    case Capability::flow_solver:
      return "a flow solver";
    case Capability::drag:
      return "the drag term";
    case Capability::cell_centred:
      return "a cell kept at the box centre";
    case Capability::activation_cue:
      return "an activation cue";
  }
  return "?";
}

}  // namespace amoeba
