// Text from outside (keys, paths, file attributes): is_utf8 accepts exactly what a JSON writer
// accepts, and one_line keeps valid sequences and replaces everything else by '?'.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "input/one_line.hpp"

namespace amoeba {
namespace {

bool json_writes(const std::string& s) {
  try {
    (void)nlohmann::json(s).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

TEST(OneLine, Utf8IsWhatAJsonWriterAccepts) {
  const std::vector<std::pair<std::string, bool>> cases = {
      {"plain ascii", true},
      {"k_\xcf\x83 = 0.05", true},  // sigma, 2 bytes
      {"\xe2\x82\xac", true},       // euro sign, 3 bytes
      {"\xf0\x9f\x98\x80", true},   // U+1F600, 4 bytes
      {"\xf4\x8f\xbf\xbf", true},   // U+10FFFF, the last code point
      {"fin\xffished", false},      // never a UTF-8 byte
      {"\xc0\xaf", false},          // overlong '/'
      {"\xe0\x80\xaf", false},      // overlong, 3 bytes
      {"\xf0\x80\x80\xaf", false},  // overlong, 4 bytes
      {"\xed\xa0\x80", false},      // a UTF-16 surrogate
      {"\xf4\x90\x80\x80", false},  // above U+10FFFF
      {"\xe2\x82", false},          // cut short
      {"\x80", false},              // a continuation byte alone
  };
  for (const auto& [text, valid] : cases) {
    EXPECT_EQ(is_utf8(text), valid) << testing::PrintToString(text);
    EXPECT_EQ(json_writes(text), valid)
        << "the JSON writer disagrees: " << testing::PrintToString(text);
    EXPECT_TRUE(is_utf8(one_line(text))) << testing::PrintToString(text);
  }
  EXPECT_EQ(one_line("fin\xffished\n"), "fin?ished?");
  EXPECT_EQ(one_line("k_\xcf\x83"), "k_\xcf\x83");
  EXPECT_EQ(one_line("\xed\xa0\x80"), "???");
}

}  // namespace
}  // namespace amoeba
