#include "io/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <variant>
#include <vector>

#include "input/atomic_file.hpp"
#include "input/fnv1a.hpp"
#include "io/child_process.hpp"
#include "io/h5.hpp"

namespace amoeba {
namespace {

// The first kSealBytes of a checkpoint (an HDF5 user block) hold "amoeba-checkpoint/1 LENGTH
// FNV1A" over the bytes after it. It is checked before HDF5 sees the file, because HDF5 1.10
// can crash on some damaged files (use after free in attribute decoding, seen when fuzzing).
constexpr hsize_t kSealBytes = 512;
constexpr const char* kSealMagic = "amoeba-checkpoint/1";

// Length and fingerprint of what follows the seal.
std::pair<std::uint64_t, std::uint64_t> digest(std::ifstream& in) {
  in.seekg(static_cast<std::streamoff>(kSealBytes));
  std::uint64_t length = 0, h = fnv1a64({});
  std::vector<char> buf(1 << 16);
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
    const auto n = static_cast<std::size_t>(in.gcount());
    h = fnv1a64({buf.data(), n}, h);
    length += n;
  }
  return {length, h};
}

std::string seal_text(std::uint64_t length, std::uint64_t h) {
  char text[96];
  std::snprintf(text, sizeof text, "%s %llu %016llx\n", kSealMagic,
                static_cast<unsigned long long>(length), static_cast<unsigned long long>(h));
  return text;
}

void seal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const auto [length, h] = digest(in);
  in.close();
  const std::string text = seal_text(length, h);
  std::fstream out(path, std::ios::binary | std::ios::in | std::ios::out);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.flush();
  if (!out) throw h5::Error(path + ": cannot write the checkpoint's seal");
}

void check_seal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(kSealBytes, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (head.rfind(std::string(kSealMagic) + " ", 0) != 0)
    throw h5::Error(path + ": not a sealed amoeba checkpoint (damaged, or from an older build)");
  if (!in) throw h5::Error(path + ": too short to be a checkpoint");
  const auto [length, h] = digest(in);
  const std::string expected = seal_text(length, h);
  if (head.compare(0, expected.size(), expected) != 0)
    throw h5::Error(path + ": damaged (length or checksum does not match its seal)");
}

std::vector<std::pair<std::string, Field*>> fields(State& s) {
  std::vector<std::pair<std::string, Field*>> out{{"phi", &s.phi}};
  for (int k = 0; k < kSpecies; ++k) out.emplace_back(std::string(kSpeciesNames[k]), &s.C[k]);
  if (s.has_velocity())
    out.insert(out.end(), {{"vx", &s.vx},
                           {"vy", &s.vy},
                           {"u_east", &s.u_east},
                           {"v_north", &s.v_north},
                           {"p", &s.p}});
  return out;
}

// The checkpoint's attributes: written from this list and compared against it on read-back.
using Attribute = std::pair<const char*, std::variant<double, std::int64_t>>;
std::vector<Attribute> attributes(const State& s, const OutputProgress& progress) {
  return {{"t", s.t},
          {"step", std::int64_t{s.step}},
          {"dt_next", s.dt_next},
          {"origin_x", s.origin[0]},
          {"origin_y", s.origin[1]},
          {"N", std::int64_t{s.grid.N}},
          {"series_done", std::int64_t{progress.series_done}},
          {"snapshots_done", std::int64_t{progress.snapshots_done}},
          {"checkpoints_done", std::int64_t{progress.checkpoints_done}},
          {"memory_com_x", progress.memory.com[0]},
          {"memory_com_y", progress.memory.com[1]},
          {"memory_t", progress.memory.t},
          {"series_rows", static_cast<std::int64_t>(progress.series_rows)},
          {"snapshot_rows", static_cast<std::int64_t>(progress.snapshot_rows)}};
}

void write_hdf5(const std::string& file_path, const State& s, const OutputProgress& progress) {
  auto file = h5::create_file(file_path, kSealBytes);
  const hid_t f = file.get();
  for (const auto& attribute : attributes(s, progress)) {
    const char* name = attribute.first;  // a plain variable: lambdas may not capture bindings
    std::visit([&](auto v) { h5::write_attr(f, name, v); }, attribute.second);
  }
  const auto N = static_cast<hsize_t>(s.grid.N);
  for (auto& [name, field] : fields(const_cast<State&>(s)))
    h5::write_array(f, "/" + name, {N, N}, field->data());
  h5::flush(f);  // write errors surface here, not in the unchecked close
}

// Reads the written file back and compares it, bit for bit, with what was to be written. HDF5
// can lose a write without reporting it (on a full disk, in the close that follows the checked
// flush); the seal is then computed over the damaged file and would vouch for it, and a resumed
// run would silently continue from another state. The comparison runs in a child process
// (succeeds_in_a_child): HDF5 can also crash, not fail, reading such a file.
void verify(const std::string& file_path, const State& s, const OutputProgress& progress) {
  const bool same = succeeds_in_a_child([&] {
    check_seal(file_path);
    auto file = h5::open_file(file_path, h5::Mode::read);
    const hid_t f = file.get();
    for (const auto& [name, value] : attributes(s, progress)) {
      const bool equal = std::holds_alternative<double>(value)
                             ? h5::read_attr_double(f, name) == std::get<double>(value)
                             : h5::read_attr_int(f, name) == std::get<std::int64_t>(value);
      if (!equal) throw h5::Error(name);
    }
    for (auto& [name, field] : fields(const_cast<State&>(s))) {
      const auto back = h5::read_all(f, "/" + name);
      if (back.size() != field->size() || !std::equal(back.begin(), back.end(), field->data()))
        throw h5::Error(name);
    }
  });
  if (!same)
    throw h5::Error(file_path + ": the checkpoint did not read back as written (a full disk?)");
}

}  // namespace

void write_checkpoint(const std::string& path, const State& s, const OutputProgress& progress) {
  const std::string tmp = path + ".tmp";
  try {
    write_hdf5(tmp, s, progress);  // closed before it is sealed
    seal(tmp);
    verify(tmp, s, progress);
  } catch (...) {
    // The previous checkpoint is untouched; no half-written .tmp is left behind.
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  sync_path(tmp);
  std::filesystem::rename(tmp, path);
  sync_path(std::filesystem::path(path).parent_path());
}

bool read_checkpoint(const std::string& path, State& s, OutputProgress& progress) {
  if (!std::filesystem::exists(path)) return false;
  check_seal(path);
  auto file = h5::open_file(path, h5::Mode::read);
  const hid_t f = file.get();
  const auto bad = [&](const std::string& what) { throw h5::Error(path + ": " + what); };
  if (h5::read_attr_int(f, "N") != s.grid.N) bad("grid does not match");
  // Everything is read and checked before the state is touched: a damaged checkpoint leaves
  // the freshly initialised state intact for a fresh start.
  const double t = h5::read_attr_double(f, "t");
  const std::int64_t step = h5::read_attr_int(f, "step");
  const double dt_next = h5::has_attr(f, "dt_next") ? h5::read_attr_double(f, "dt_next") : 0.0;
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
  if (!std::isfinite(dt_next) || dt_next < 0) bad("non-finite or negative proposed step");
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
  s.dt_next = dt_next;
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
