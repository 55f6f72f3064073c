#pragma once
// How numbers and durations are written in messages and progress lines, the same everywhere.
#include <string>
#include <vector>

namespace amoeba {

// Shortest form with `significant` digits ("0.001", "1e+08").
std::string format_number(double value, int significant = 6);

// A wall duration: "1h02m", "3m05s", "12s"; "unknown" when negative, not finite or beyond
// 1e9 s (the first estimates of a rate say nothing).
std::string format_duration(double seconds);

// Names in a message: "phi, a, vx" (or with another separator).
std::string format_list(const std::vector<std::string>& items, const std::string& separator = ", ");

}  // namespace amoeba
