#include "effects/effect.hpp"

namespace amoeba {
namespace {

// Calls f(stage name, hooks) for every stage, in the order of a step.
template <class S, class F>
void each_stage(S& s, F&& f) {
  f("stability", s.stability);
  f("species_linearise", s.species_linearise);
  f("normal_force", s.normal_force);
  f("force", s.force);
  f("flow", s.flow);
  f("species_rhs", s.species_rhs);
  f("species_increment", s.species_increment);
  f("species_implicit", s.species_implicit);
  f("species_close", s.species_close);
  f("shape", s.shape);
  f("after_step", s.after_step);
}

}  // namespace

std::map<std::string, std::vector<std::string>> Schedule::names() const {
  std::map<std::string, std::vector<std::string>> out;
  each_stage(*this, [&](const char* stage, const auto& hooks) {
    for (const auto& h : hooks) out[stage].push_back(h.effect);
  });
  return out;
}

std::map<std::string, std::pair<double, long>> Schedule::timings() const {
  std::map<std::string, std::pair<double, long>> out;
  each_stage(*this, [&](const char*, const auto& hooks) {
    for (const auto& h : hooks) {
      out[h.effect].first += h.seconds;
      out[h.effect].second += h.calls;
    }
  });
  return out;
}

void Schedule::stamp(const std::string& effect) {
  each_stage(*this, [&](const char*, auto& hooks) {
    for (auto& h : hooks)
      if (h.effect.empty()) h.effect = effect;
  });
}

}  // namespace amoeba
