#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

#include "io/h5.hpp"

namespace amoeba {
namespace {

void fsync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

std::vector<std::pair<std::string, Field*>> fields(State& s) {
  std::vector<std::pair<std::string, Field*>> out{{"phi", &s.phi}};
  for (int k = 0; k < kSpecies; ++k) out.emplace_back(std::string(kSpeciesNames[k]), &s.C[k]);
  if (s.has_velocity())
    out.insert(out.end(), {{"vx", &s.vx}, {"vy", &s.vy}, {"u_east", &s.u_east},
                           {"v_north", &s.v_north}, {"p", &s.p}});
  return out;
}

}  // namespace

void write_checkpoint(const std::string& path, const State& s, const OutputProgress& progress) {
  const std::string tmp = path + ".tmp";
  try {
    auto file = h5::open_file(tmp, h5::Mode::truncate);
    const hid_t f = file.get();
    h5::write_attr(f, "t", s.t);
    h5::write_attr(f, "step", std::int64_t{s.step});
    h5::write_attr(f, "origin_x", s.origin[0]);
    h5::write_attr(f, "origin_y", s.origin[1]);
    h5::write_attr(f, "N", std::int64_t{s.grid.N});
    h5::write_attr(f, "series_done", std::int64_t{progress.series_done});
    h5::write_attr(f, "snapshots_done", std::int64_t{progress.snapshots_done});
    h5::write_attr(f, "checkpoints_done", std::int64_t{progress.checkpoints_done});
    h5::write_attr(f, "memory_com_x", progress.memory.com[0]);
    h5::write_attr(f, "memory_com_y", progress.memory.com[1]);
    h5::write_attr(f, "memory_t", progress.memory.t);
    h5::write_attr(f, "series_rows", static_cast<std::int64_t>(progress.series_rows));
    h5::write_attr(f, "snapshot_rows", static_cast<std::int64_t>(progress.snapshot_rows));
    const auto N = static_cast<hsize_t>(s.grid.N);
    for (auto& [name, field] : fields(const_cast<State&>(s)))
      h5::write_array(f, "/" + name, {N, N}, field->data());
    h5::flush(f);
  } catch (...) {
    // The previous checkpoint is untouched; no half-written .tmp is left behind.
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  fsync_path(tmp);
  std::filesystem::rename(tmp, path);
  fsync_path(std::filesystem::path(path).parent_path().string());
}

bool read_checkpoint(const std::string& path, State& s, OutputProgress& progress) {
  if (!std::filesystem::exists(path)) return false;
  auto file = h5::open_file(path, h5::Mode::read);
  const hid_t f = file.get();
  const auto bad = [&](const std::string& what) { throw h5::Error(path + ": " + what); };
  if (h5::read_attr_int(f, "N") != s.grid.N) bad("grid does not match");
  // Everything is read and checked before the state is touched: a damaged checkpoint leaves
  // the freshly initialised state intact for a fresh start.
  const double t = h5::read_attr_double(f, "t");
  const std::int64_t step = h5::read_attr_int(f, "step");
  const std::array<double, 2> origin{h5::read_attr_double(f, "origin_x"),
                                     h5::read_attr_double(f, "origin_y")};
  OutputProgress p;
  p.series_done = h5::read_attr_int(f, "series_done");
  p.snapshots_done = h5::read_attr_int(f, "snapshots_done");
  p.checkpoints_done = h5::read_attr_int(f, "checkpoints_done");
  p.memory = {{h5::read_attr_double(f, "memory_com_x"), h5::read_attr_double(f, "memory_com_y")},
              h5::read_attr_double(f, "memory_t")};
  const std::int64_t series_rows = h5::read_attr_int(f, "series_rows");
  const std::int64_t snapshot_rows = h5::read_attr_int(f, "snapshot_rows");
  const bool finite = std::isfinite(t) && std::isfinite(origin[0]) && std::isfinite(origin[1]) &&
                      std::isfinite(p.memory.com[0]) && std::isfinite(p.memory.com[1]) &&
                      std::isfinite(p.memory.t);
  if (!finite || t < 0) bad("non-finite or negative time or position");
  if (step < 0 || p.series_done < 0 || p.snapshots_done < 0 || p.checkpoints_done < 0 ||
      series_rows < 0 || series_rows > p.series_done || snapshot_rows < 0 ||
      snapshot_rows > p.snapshots_done)
    bad("inconsistent output counters");
  p.series_rows = static_cast<std::size_t>(series_rows);
  p.snapshot_rows = static_cast<std::size_t>(snapshot_rows);
  const auto N = static_cast<hsize_t>(s.grid.N);
  std::vector<std::vector<double>> values;
  for (auto& [name, field] : fields(s)) {
    if (!h5::exists(f, "/" + name) || h5::dims(f, "/" + name) != std::vector<hsize_t>{N, N})
      bad("field " + name + " is missing or has the wrong shape");
    values.push_back(h5::read_all(f, "/" + name));
    if (values.back().size() != field->size()) bad("field " + name + " has wrong size");
  }
  s.t = t;
  s.step = step;
  s.origin = origin;
  progress = p;
  std::size_t k = 0;
  for (auto& named : fields(s)) {
    std::copy(values[k].begin(), values[k].end(), named.second->data());
    ++k;
  }
  s.phi_changed();
  return true;
}

}  // namespace amoeba
