#pragma once
// FNV-1a, 64 bit: a fast fingerprint of bytes (point ids, checkpoint checksums); not for
// adversaries, which is enough to tell a damaged file from a whole one.
#include <cstdint>
#include <string_view>

namespace amoeba {

inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace amoeba
