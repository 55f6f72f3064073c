#include "input/format.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace amoeba {

std::string format_number(double value, int significant) {
  std::ostringstream os;
  os.precision(significant);
  os << value;
  return os.str();
}

std::string format_duration(double seconds) {
  if (!(seconds >= 0 && seconds < 1e9)) return "unknown";  // also NaN: lround would be undefined
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

std::string format_list(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

}  // namespace amoeba
