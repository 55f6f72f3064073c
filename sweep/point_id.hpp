#pragma once
// A point is named by what it simulates: the hash of its resolved scene in canonical form.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace amoeba::sweep {

// FNV-1a, 64 bit: enough to tell a few million scenes apart; no dependency.
std::uint64_t fnv1a64(std::string_view bytes);

// 16 lowercase hex digits of fnv1a64(scene.dump()); dump() sorts object keys, so two scenes
// that compare equal always get the same id whatever order their keys were written in.
std::string point_id(const nlohmann::json& scene);

}  // namespace amoeba::sweep
