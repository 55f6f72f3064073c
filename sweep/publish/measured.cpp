#include "sweep/publish/measured.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "input/format.hpp"
#include "input/input_error.hpp"

namespace amoeba::sweep {
namespace {

using Row = std::vector<std::string>;

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// "| a | b |" -> {"a", "b"}.
Row cells(const std::string& line) {
  Row out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|') {
      out.push_back(trimmed(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

bool separator(const Row& r) {
  return !r.empty() && std::all_of(r.begin(), r.end(), [](const std::string& c) {
    return !c.empty() && c.find_first_not_of("-: ") == std::string::npos;
  });
}

// The tables of a Markdown text: runs of lines that start with '|', header first, the
// separator line dropped.
std::vector<std::vector<Row>> tables_in(const std::string& text) {
  std::vector<std::vector<Row>> out;
  std::istringstream in(text);
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '|') {
      inside = false;
      continue;
    }
    if (!inside) out.emplace_back();
    inside = true;
    Row r = cells(line);
    if (!separator(r)) out.back().push_back(std::move(r));
  }
  return out;
}

std::string underscored(std::string s) {
  std::replace(s.begin(), s.end(), ' ', '_');
  return s;
}

bool counting_number(const std::string& s) {
  return !s.empty() && s.size() < 6 && s[0] != '0' &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The index (from 0) of `key` among `names` (by text with '_' for spaces, or by number from 1).
std::size_t find_named(const std::vector<std::string>& names, const std::string& key,
                       const std::string& what, const std::string& where) {
  if (counting_number(key)) {
    const std::size_t n = std::stoul(key);
    if (n <= names.size()) return n - 1;
  } else {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (underscored(names[i]) == key) return i;
  }
  std::vector<std::string> known;
  for (const auto& n : names) known.push_back(underscored(n));
  throw InputError("measured: " + where + ": no " + what + " '" + key +
                   "' (there: " + format_list(known) + ")");
}

double number_in(const std::string& cell, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError("measured: " + where + ": the cell '" + cell +
                     "' is not a number (scale=, digits= and over= need one)");
  return v;
}

double positive_option(const GeneratorArgs& a, const char* key, double fallback) {
  if (!a.options.count(key)) return fallback;
  const std::string& text = a.options.at(key);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v > 0) || !std::isfinite(v))
    throw InputError(std::string("measured: ") + key + " must be a number > 0, got '" + text + "'");
  return v;
}

}  // namespace

std::string measured_cell(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "measured", {"row", "column", "table", "scale", "digits", "over"});
  if (a.tables.size() != 1)
    throw InputError("measured: needs exactly one file (results/FILE.md, named FILE)");
  for (const char* key : {"row", "column"})
    if (!a.options.count(key)) throw InputError(std::string("measured: needs ") + key + "=");
  const std::string file = "results/" + a.tables.front() + ".md";
  std::ifstream in(data.root() / file);
  if (!in) throw InputError("measured: " + file + ": cannot be read");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto tables = tables_in(text);
  std::size_t t = 0;
  if (a.options.count("table")) {
    const std::string& n = a.options.at("table");
    if (!counting_number(n) || std::stoul(n) > tables.size())
      throw InputError("measured: table: " + n + " is not a table of " + file + " (it has " +
                       std::to_string(tables.size()) + ")");
    t = std::stoul(n) - 1;
  }
  if (tables.empty() || tables[t].size() < 2)
    throw InputError("measured: " + file + ": no table with a row to quote");
  const auto& table = tables[t];
  const std::string where = file + " table " + std::to_string(t + 1);
  const std::size_t column = find_named(table.front(), a.options.at("column"), "column", where);
  std::vector<std::string> firsts;
  for (std::size_t r = 1; r < table.size(); ++r)
    firsts.push_back(table[r].empty() ? std::string() : table[r].front());
  const auto cell = [&](const std::string& key) {
    const std::size_t row = 1 + find_named(firsts, key, "row", where);
    if (column >= table[row].size())
      throw InputError("measured: " + where + ": row '" + key + "' has no cell in column " +
                       std::to_string(column + 1));
    return table[row][column];
  };
  const std::string text_of_cell = cell(a.options.at("row"));
  const bool numeric =
      a.options.count("scale") || a.options.count("digits") || a.options.count("over");
  if (!numeric) return text_of_cell;
  // A number: scaled (0.0534 -> 5.34 %), or as a multiple of another row's (a cost ratio).
  double v = number_in(text_of_cell, where) * positive_option(a, "scale", 1);
  if (a.options.count("over")) {
    const double base = number_in(cell(a.options.at("over")), where);
    if (base == 0) throw InputError("measured: " + where + ": over= names a row whose cell is 0");
    v /= base;
  }
  const double digits = positive_option(a, "digits", 3);
  if (digits != std::floor(digits) || digits > 17)
    throw InputError("measured: digits must be a whole number from 1 to 17");
  return format_number(v, static_cast<int>(digits));
}

}  // namespace amoeba::sweep
