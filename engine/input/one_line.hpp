#pragma once
// Error messages built from outside text (keys, paths, file bytes) must stay one printable line
// of bounded length: the exit-2 contract is "one line naming the key and the rule".
#include <string>

namespace amoeba {

std::string one_line(const std::string& text);

// Whether text is valid UTF-8 (what a JSON writer accepts): text read from a file must be
// checked before it reaches a JSON document.
bool is_utf8(const std::string& text);

}  // namespace amoeba
