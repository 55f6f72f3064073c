#include "effects/effect.hpp"

namespace amoeba {
namespace {

template <class Hooks>
void collect_names(std::map<std::string, std::vector<std::string>>& out, const char* stage,
                   const Hooks& hooks) {
  for (const auto& h : hooks) out[stage].push_back(h.effect);
}

template <class Hooks>
void collect_timings(std::map<std::string, std::pair<double, long>>& out, const Hooks& hooks) {
  for (const auto& h : hooks) {
    out[h.effect].first += h.seconds;
    out[h.effect].second += h.calls;
  }
}

}  // namespace

std::map<std::string, std::vector<std::string>> Schedule::names() const {
  std::map<std::string, std::vector<std::string>> out;
  collect_names(out, "stability", stability);
  collect_names(out, "species_linearise", species_linearise);
  collect_names(out, "normal_force", normal_force);
  collect_names(out, "force", force);
  collect_names(out, "flow", flow);
  collect_names(out, "species_rhs", species_rhs);
  collect_names(out, "species_increment", species_increment);
  collect_names(out, "species_implicit", species_implicit);
  collect_names(out, "species_close", species_close);
  collect_names(out, "shape", shape);
  collect_names(out, "after_step", after_step);
  return out;
}

std::map<std::string, std::pair<double, long>> Schedule::timings() const {
  std::map<std::string, std::pair<double, long>> out;
  collect_timings(out, stability);
  collect_timings(out, species_linearise);
  collect_timings(out, normal_force);
  collect_timings(out, force);
  collect_timings(out, flow);
  collect_timings(out, species_rhs);
  collect_timings(out, species_increment);
  collect_timings(out, species_implicit);
  collect_timings(out, species_close);
  collect_timings(out, shape);
  collect_timings(out, after_step);
  return out;
}

}  // namespace amoeba
