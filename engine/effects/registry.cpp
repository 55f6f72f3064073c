// The explicit list of effects a scene can enable. Adding an effect: its own file (a factory and
// its options' declaration), its test, and one entry here (with the two declarations above it).
//
// The order is the call order within every stage of the step (and the order of construction,
// so a provider publishes its couplings before the effects that use them). It is part of the
// numerics: `levelset` transports phi before `reinit` restores its profile, `drag` comes
// before the `flow` that takes its term, `flow` before `tension`, whose stability limit depends
// on the flow's inertia and drag, `chemotaxis` before the `reactions` that read its cue.
#include "effects/effect.hpp"

namespace amoeba {

std::unique_ptr<Effect> make_advection(EffectContext&);
std::shared_ptr<const Block> advection_options();
std::unique_ptr<Effect> make_area(EffectContext&);
std::shared_ptr<const Block> area_options();
std::unique_ptr<Effect> make_chemotaxis(EffectContext&);
std::shared_ptr<const Block> chemotaxis_options();
std::unique_ptr<Effect> make_comoving(EffectContext&);
std::shared_ptr<const Block> comoving_options();
std::unique_ptr<Effect> make_diffusion(EffectContext&);
std::shared_ptr<const Block> diffusion_options();
std::unique_ptr<Effect> make_drag(EffectContext&);
std::shared_ptr<const Block> drag_options();
std::unique_ptr<Effect> make_fault(EffectContext&);
std::shared_ptr<const Block> fault_options();
std::unique_ptr<Effect> make_flow(EffectContext&);
std::shared_ptr<const Block> flow_options();
std::unique_ptr<Effect> make_levelset(EffectContext&);
std::shared_ptr<const Block> levelset_options();
std::unique_ptr<Effect> make_marangoni(EffectContext&);
std::shared_ptr<const Block> marangoni_options();
std::unique_ptr<Effect> make_prescribed_flow(EffectContext&);
std::shared_ptr<const Block> prescribed_flow_options();
std::unique_ptr<Effect> make_protrusion(EffectContext&);
std::shared_ptr<const Block> protrusion_options();
std::unique_ptr<Effect> make_reactions(EffectContext&);
std::shared_ptr<const Block> reactions_options();
std::unique_ptr<Effect> make_reinit(EffectContext&);
std::shared_ptr<const Block> reinit_options();
std::unique_ptr<Effect> make_tension(EffectContext&);
std::shared_ptr<const Block> tension_options();

const char* describe(Capability c) {
  switch (c) {
    case Capability::velocity: return "a velocity";
    case Capability::flow_solver: return "a flow solver";
    case Capability::drag: return "the drag term";
    case Capability::cell_centred: return "a cell kept at the box centre";
    case Capability::activation_cue: return "an activation cue";
  }
  return "?";
}

const std::vector<EffectEntry>& effect_registry() {
  using C = Capability;
  static const std::vector<EffectEntry> registry{
      {"advection", make_advection, advection_options, {}, {C::velocity}, {}},
      {"area", make_area, area_options, {}, {}, {}},
      {"comoving", make_comoving, comoving_options, {C::cell_centred}, {}, {}},
      {"chemotaxis", make_chemotaxis, chemotaxis_options, {C::activation_cue}, {C::cell_centred},
       {}},
      {"diffusion", make_diffusion, diffusion_options, {}, {}, {}},
      {"drag", make_drag, drag_options, {C::drag}, {C::flow_solver}, {}},
      {"fault", make_fault, fault_options, {}, {}, {}},
      {"flow", make_flow, flow_options, {C::velocity, C::flow_solver}, {}, {C::drag}},
      {"levelset", make_levelset, levelset_options, {}, {C::velocity}, {}},
      {"marangoni", make_marangoni, marangoni_options, {}, {}, {}},
      {"prescribed_flow", make_prescribed_flow, prescribed_flow_options, {C::velocity}, {}, {}},
      {"protrusion", make_protrusion, protrusion_options, {}, {}, {}},
      {"reactions", make_reactions, reactions_options, {}, {}, {C::activation_cue}},
      {"reinit", make_reinit, reinit_options, {}, {}, {}},
      {"tension", make_tension, tension_options, {}, {}, {C::flow_solver, C::drag}},
  };
  return registry;
}

}  // namespace amoeba
