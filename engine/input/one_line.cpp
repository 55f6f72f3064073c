#include "input/one_line.hpp"

namespace amoeba {
namespace {

// Length of the valid UTF-8 sequence starting at s[i], or 0.
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  return n;
}

// Control characters and bytes that are not UTF-8 become '?'.
std::string printable(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      out += (c < 0x20 || c == 0x7f) ? '?' : text[i];
      ++i;
    } else if (const std::size_t n = utf8_length(text, i)) {
      out.append(text, i, n);
      i += n;
    } else {
      out += '?';
      ++i;
    }
  }
  return out;
}

}  // namespace

std::string one_line(const std::string& text) {
  constexpr std::size_t kHead = 400, kTail = 200;  // long keys or values are cut in the middle
  if (text.size() <= kHead + kTail + 5) return printable(text);
  return printable(text.substr(0, kHead)) + " ... " +
         printable(text.substr(text.size() - kTail));
}

}  // namespace amoeba
