// Point states: the enum the code holds and the words the database stores, converted at the
// database edge by one pair. The words are those of the schema's CHECK constraint, so a
// database written by this build holds the same bytes as one written before the enum.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "sweep/store/point_state.hpp"
#include "sweep/store/sqlite.hpp"

namespace {

using namespace amoeba::sweep;

TEST(PointState, EveryStateRoundTripsThroughItsWord) {
  std::set<std::string> words;
  for (const PointState s : kPointStates) {
    EXPECT_EQ(point_state_from_string(to_string(s)), s) << to_string(s);
    words.insert(to_string(s));
  }
  EXPECT_EQ(words.size(), std::size(kPointStates)) << "two states share a word";
}

TEST(PointState, TheWordsAreTheSchemasStates) {
  std::ifstream in(std::string(AMOEBA_SOURCE_DIR) + "/schemas/sweep.sql");
  std::stringstream sql;
  sql << in.rdbuf();
  const std::string text = sql.str();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(CHECK \(state IN \(([^)]*)\)\))")));
  std::set<std::string> schema;
  const std::string list = m[1];
  const std::regex quoted("'([a-z_]+)'");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), quoted);
       it != std::sregex_iterator(); ++it)
    schema.insert((*it)[1]);
  std::set<std::string> ours;
  for (const PointState s : kPointStates) ours.insert(to_string(s));
  EXPECT_EQ(ours, schema);
  EXPECT_STREQ(to_string(PointState::Pending), "pending");  // the column's default
}

TEST(PointState, AnUnknownWordIsAnErrorNamingIt) {
  try {
    point_state_from_string("runnning");
    FAIL() << "no error";
  } catch (const DbError& e) {
    EXPECT_NE(std::string(e.what()).find("'runnning'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("points.state"), std::string::npos) << e.what();
  }
}

}  // namespace
