#pragma once
// The four species of the model and where each is confined.
#include <array>
#include <string_view>

#include "core/field.hpp"

namespace amoeba {

enum class Confinement { cortex, bulk };

// Order fixed everywhere (arrays, files): activator a, complex c, substrate s, inhibitor in.
inline constexpr int kSpecies = 4;
inline constexpr int kActivator = 0, kComplex = 1, kSubstrate = 2, kInhibitor = 3;
inline constexpr std::array<std::string_view, kSpecies> kSpeciesNames{"a", "c", "s", "in"};
inline constexpr std::array<Confinement, kSpecies> kSpeciesConfinement{
    Confinement::cortex, Confinement::cortex, Confinement::bulk, Confinement::bulk};

using SpeciesFields = std::array<Field, kSpecies>;

}  // namespace amoeba
