#include "analysis/run_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "input/format.hpp"
#include "input/input_error.hpp"
#include "input/one_line.hpp"
#include "io/snapshot_layout.hpp"

namespace amoeba::analysis {
namespace {

bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

void require(hid_t file, const std::string& path) {
  if (!h5::exists(file, path)) throw InputError("run file has no " + path);
}

// A text attribute of the file, or `absent`; it goes into the analysis' JSON, so it must be
// UTF-8.
std::string text_attr(hid_t file, const char* name, const char* absent) {
  if (!h5::has_attr(file, name)) return absent;
  std::string text = h5::read_attr_string(file, name);
  if (!is_utf8(text))
    throw InputError(std::string("run file attribute ") + name + ": not UTF-8 text");
  return text;
}

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

bool RunReader::not_kept(const std::string& name) const {
  return std::find(not_kept_.begin(), not_kept_.end(), name) != not_kept_.end();
}

std::string RunReader::missing(const std::string& name) const {
  std::string out = "run file has no /snapshots/" + name;
  if (not_kept(name)) out += " (the run did not keep it: output.fields " + format_list(kept_) + ")";
  return out;
}

RunReader::RunReader(const std::string& path) : file_(h5::open_file(path, h5::Mode::read)) {
  const hid_t f = file_.get();
  require(f, "/grid");
  {
    h5::Handle grid = h5::open_group(f, "/grid");
    L_ = h5::read_attr_double(grid.get(), "L");
    N_ = static_cast<int>(h5::read_attr_int(grid.get(), "N"));
  }
  if (!(L_ > 0) || !std::isfinite(L_) || N_ < 4) throw InputError("run file has an invalid /grid");
  status_ = text_attr(f, "status", "unknown");
  stop_reason_ = text_attr(f, "stop_reason", "");

  for (const char* name : {"/snapshots/t", "/snapshots/origin"}) require(f, name);
  kept_ = stored_snapshot_fields(f);
  if (h5::exists(f, "/snapshots")) {
    h5::Handle snapshots = h5::open_group(f, "/snapshots");
    if (h5::has_attr(snapshots.get(), "not_kept"))  // format 2
      not_kept_ = words(h5::read_attr_string(snapshots.get(), "not_kept"));
  }
  for (const char* name : {"phi", "a"})
    if (std::find(kept_.begin(), kept_.end(), name) == kept_.end()) throw InputError(missing(name));
  times_ = h5::read_all(f, "/snapshots/t");
  origins_ = h5::read_all(f, "/snapshots/origin");
  const std::size_t n = times_.size();
  if (origins_.size() != 2 * n) throw InputError("/snapshots/origin does not match /snapshots/t");
  if (!all_finite(times_) || !all_finite(origins_))
    throw InputError("non-finite snapshot times or origins");
  for (std::size_t i = 1; i < n; ++i)
    if (!(times_[i] > times_[i - 1])) throw InputError("snapshot times are not increasing");

  const std::vector<hsize_t> field_dims{n, static_cast<hsize_t>(N_), static_cast<hsize_t>(N_)};
  for (const char* name : {"/snapshots/phi", "/snapshots/a"})
    if (h5::dims(f, name) != field_dims)
      throw InputError(std::string(name) + " does not have shape (nsnap, N, N)");
  has_flow_ = h5::exists(f, "/snapshots/vx") && h5::exists(f, "/snapshots/vy") &&
              h5::dims(f, "/snapshots/vx") == field_dims &&
              h5::dims(f, "/snapshots/vy") == field_dims;

  // An unstable run stopped on a blow-up: analyse what it has before the first broken snapshot.
  if (status_ == "unstable")
    while (!times_.empty() && !all_finite(h5::read_row(f, "/snapshots/phi", times_.size() - 1))) {
      times_.pop_back();
      ++dropped_;
    }
}

std::vector<double> RunReader::field_row(const std::string& name, std::size_t i) const {
  std::vector<double> row = h5::read_row(file_.get(), "/snapshots/" + name, i);
  if (!all_finite(row))
    throw InputError("non-finite value in /snapshots/" + name +
                     " at t = " + std::to_string(times_[i]));
  return row;
}

Snapshot RunReader::snapshot(std::size_t i, bool with_flow) const {
  Snapshot s;
  s.t = times_[i];
  s.origin = {origins_[2 * i], origins_[2 * i + 1]};
  s.phi = field_row("phi", i);
  s.a = field_row("a", i);
  if (with_flow && has_flow_) {
    s.vx = field_row("vx", i);
    s.vy = field_row("vy", i);
  }
  return s;
}

}  // namespace amoeba::analysis
