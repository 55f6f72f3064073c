#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>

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
  {
    auto file = h5::open_file(tmp, h5::Mode::truncate);
    const hid_t f = file.get();
    h5::write_attr(f, "t", s.t);
    h5::write_attr(f, "step", std::int64_t{s.step});
    h5::write_attr(f, "dt_next", s.dt_next);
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
  }
  fsync_path(tmp);
  std::filesystem::rename(tmp, path);
  fsync_path(std::filesystem::path(path).parent_path().string());
}

bool read_checkpoint(const std::string& path, State& s, OutputProgress& progress) {
  if (!std::filesystem::exists(path)) return false;
  auto file = h5::open_file(path, h5::Mode::read);
  const hid_t f = file.get();
  if (h5::read_attr_int(f, "N") != s.grid.N) throw h5::Error(path + ": grid does not match");
  s.t = h5::read_attr_double(f, "t");
  s.step = h5::read_attr_int(f, "step");
  s.dt_next = h5::has_attr(f, "dt_next") ? h5::read_attr_double(f, "dt_next") : 0.0;
  s.origin = {h5::read_attr_double(f, "origin_x"), h5::read_attr_double(f, "origin_y")};
  progress.series_done = h5::read_attr_int(f, "series_done");
  progress.snapshots_done = h5::read_attr_int(f, "snapshots_done");
  progress.checkpoints_done = h5::read_attr_int(f, "checkpoints_done");
  progress.memory = {{h5::read_attr_double(f, "memory_com_x"),
                      h5::read_attr_double(f, "memory_com_y")},
                     h5::read_attr_double(f, "memory_t")};
  progress.series_rows = static_cast<std::size_t>(h5::read_attr_int(f, "series_rows"));
  progress.snapshot_rows = static_cast<std::size_t>(h5::read_attr_int(f, "snapshot_rows"));
  for (auto& [name, field] : fields(s)) {
    const auto values = h5::read_all(f, "/" + name);
    if (values.size() != field->size()) throw h5::Error(path + ": field " + name + " has wrong size");
    std::copy(values.begin(), values.end(), field->data());
  }
  s.phi_changed();
  return true;
}

}  // namespace amoeba
