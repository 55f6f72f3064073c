// The explicit list of effects a scene can enable. Adding an effect: its own file with a
// factory, plus one declaration and one entry here.
#include "effects/effect.hpp"

namespace amoeba {

std::unique_ptr<Effect> make_diffusion(EffectContext&);
std::unique_ptr<Effect> make_reactions(EffectContext&);
std::unique_ptr<Effect> make_advection(EffectContext&);
std::unique_ptr<Effect> make_prescribed_flow(EffectContext&);
std::unique_ptr<Effect> make_fault(EffectContext&);
std::unique_ptr<Effect> make_levelset(EffectContext&);
std::unique_ptr<Effect> make_reinit(EffectContext&);
std::unique_ptr<Effect> make_flow(EffectContext&);
std::unique_ptr<Effect> make_tension(EffectContext&);
std::unique_ptr<Effect> make_marangoni(EffectContext&);
std::unique_ptr<Effect> make_protrusion(EffectContext&);
std::unique_ptr<Effect> make_area(EffectContext&);
std::unique_ptr<Effect> make_drag(EffectContext&);
std::unique_ptr<Effect> make_comoving(EffectContext&);

const std::map<std::string, EffectFactory>& effect_registry() {
  static const std::map<std::string, EffectFactory> registry{
      {"diffusion", make_diffusion},
      {"reactions", make_reactions},
      {"advection", make_advection},
      {"prescribed_flow", make_prescribed_flow},
      {"fault", make_fault},
      {"levelset", make_levelset},
      {"reinit", make_reinit},
      {"flow", make_flow},
      {"tension", make_tension},
      {"marangoni", make_marangoni},
      {"protrusion", make_protrusion},
      {"area", make_area},
      {"drag", make_drag},
      {"comoving", make_comoving},
  };
  return registry;
}

}  // namespace amoeba
