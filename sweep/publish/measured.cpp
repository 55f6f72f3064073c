#include "sweep/publish/measured.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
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

// "| a | b \| c | d" -> {"a", "b | c", "d"}: an escaped pipe is text, the last cell may lack
// its closing pipe (GitHub's tables allow both).
Row cells(const std::string& line) {
  Row out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (line[i] == '|') {
      out.push_back(trimmed(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  if (!trimmed(cell).empty()) out.push_back(trimmed(cell));
  return out;
}

bool separator(const Row& r) {
  return !r.empty() && std::all_of(r.begin(), r.end(), [](const std::string& c) {
    return !c.empty() && c.find('-') != std::string::npos &&
           c.find_first_not_of("-: ") == std::string::npos;
  });
}

// The tables of a Markdown text as GitHub reads them: a line starting with '|' followed by a
// separator line is a header; every '|' line after them, up to the next other line, is a data
// row (a row of dashes too). Lines inside fenced code blocks are not tables.
std::vector<std::vector<Row>> tables_in(const std::string& text) {
  std::vector<std::vector<Row>> out;
  std::istringstream in(text);
  std::vector<Row> run;  // consecutive '|' lines
  bool fenced = false;
  const auto flush = [&] {
    for (std::size_t i = 0; i + 1 < run.size(); ++i)
      if (separator(run[i + 1])) {
        std::vector<Row> table{run[i]};
        table.insert(table.end(), run.begin() + static_cast<std::ptrdiff_t>(i) + 2, run.end());
        out.push_back(std::move(table));
        break;
      }
    run.clear();
  };
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) {
      flush();
      fenced = !fenced;
      continue;
    }
    if (fenced || line.empty() || line[0] != '|') {
      flush();
      continue;
    }
    run.push_back(cells(line));
  }
  flush();
  return out;
}

std::string underscored(std::string s) {
  std::replace(s.begin(), s.end(), ' ', '_');
  return s;
}

// "#3" -> 3; 0 if `key` is not a position.
std::size_t position(const std::string& key) {
  if (key.size() < 2 || key.size() > 6 || key[0] != '#' || key[1] == '0') return 0;
  if (!std::all_of(key.begin() + 1, key.end(), [](unsigned char c) { return std::isdigit(c); }))
    return 0;
  return std::stoul(key.substr(1));
}

// The index (from 0) of `key` among `names`: by its text with '_' for spaces, which must name
// exactly one, or by position, #N counted from 1.
std::size_t find_named(const std::vector<std::string>& names, const std::string& key,
                       const std::string& what, const std::string& where) {
  if (const std::size_t n = position(key)) {
    if (n <= names.size()) return n - 1;
    throw InputError("measured: " + where + ": no " + what + " " + key + " (there are " +
                     std::to_string(names.size()) + ")");
  }
  std::vector<std::size_t> hits;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (underscored(names[i]) == key) hits.push_back(i);
  if (hits.size() == 1) return hits.front();
  if (hits.size() > 1) {
    std::vector<std::string> at;
    for (std::size_t h : hits) at.push_back("#" + std::to_string(h + 1));
    throw InputError("measured: " + where + ": " + what + " '" + key + "' names " +
                     format_list(at) + "; name one by its position");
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

// D significant digits, trailing zeros kept, in positional notation where that is at most
// 15 digits long (prose, not 6e+04).
std::string significant(double v, int digits) {
  std::ostringstream os;
  if (v == 0) {
    os << std::fixed << std::setprecision(std::max(0, digits - 1)) << 0.0;
    return os.str();
  }
  // Rounded first: rounding may carry into the next decade (9.96 at 2 digits is 10).
  const double rounded = std::stod(format_number(v, digits));
  const int e = static_cast<int>(std::floor(std::log10(std::abs(rounded))));
  if (e >= -5 && e < 15)
    os << std::fixed << std::setprecision(std::max(0, digits - 1 - e)) << rounded;
  else
    os << std::scientific << std::setprecision(digits - 1) << v;
  return os.str();
}

}  // namespace

std::string measured_cell(const GeneratorArgs& a, PublishData& data) {
  check_options(a, "measured", {"row", "column", "table", "scale", "digits", "over"});
  if (a.tables.size() != 1)
    throw InputError("measured: needs exactly one file (results/FILE.md, named FILE)");
  const std::string& name = a.tables.front();
  if (name.find('/') != std::string::npos || name.find("..") != std::string::npos)
    throw InputError("measured: '" + name + "': a file of results/, named without a folder");
  for (const char* key : {"row", "column"})
    if (!a.options.count(key)) throw InputError(std::string("measured: needs ") + key + "=");
  const std::string file = "results/" + name + ".md";
  std::ifstream in(data.root() / file);
  if (!in) throw InputError("measured: " + file + ": cannot be read");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto tables = tables_in(text);
  std::size_t t = 0;
  if (a.options.count("table")) {
    const std::string& n = a.options.at("table");
    const std::size_t k = position("#" + n);
    if (k == 0 || k > tables.size())
      throw InputError("measured: table: " + n + " is not a table of " + file + " (it has " +
                       std::to_string(tables.size()) + ")");
    t = k - 1;
  }
  if (tables.empty() || tables[t].size() < 2)
    throw InputError("measured: " + file + ": no table with a row to quote");
  const auto& table = tables[t];
  const std::string where = file + " table " + std::to_string(t + 1);
  const std::size_t column = find_named(table.front(), a.options.at("column"), "column", where);
  std::vector<std::string> firsts;
  for (std::size_t r = 1; r < table.size(); ++r)
    firsts.push_back(table[r].empty() ? std::string() : table[r].front());
  const auto cell = [&](const char* option) {
    const std::string& key = a.options.at(option);
    const std::size_t row =
        1 + find_named(firsts, key, std::string(option) == "over" ? "over= row" : "row", where);
    if (column >= table[row].size())
      throw InputError("measured: " + where + ": row '" + key + "' has no cell in column " +
                       std::to_string(column + 1));
    const std::string& c = table[row][column];
    // A cell that is itself published would nest markers and quote a value not yet remade.
    if (c.find("<!--") != std::string::npos)
      throw InputError("measured: " + where + ": the cell at row '" + key +
                       "' holds a publish marker; quote the table it was published from");
    return c;
  };
  const std::string text_of_cell = cell("row");
  const bool numeric =
      a.options.count("scale") || a.options.count("digits") || a.options.count("over");
  if (!numeric) return text_of_cell;
  // A number: scaled (0.0534 -> 5.34 %), or as a multiple of another row's (a cost ratio).
  double v = number_in(text_of_cell, where) * positive_option(a, "scale", 1);
  if (a.options.count("over")) {
    const double base = number_in(cell("over"), where);
    if (base == 0) throw InputError("measured: " + where + ": the over= row's cell is 0");
    v /= base;
  }
  const double digits = positive_option(a, "digits", 3);
  if (digits != std::floor(digits) || digits > 17)
    throw InputError("measured: digits must be a whole number from 1 to 17");
  return significant(v, static_cast<int>(digits));
}

}  // namespace amoeba::sweep
