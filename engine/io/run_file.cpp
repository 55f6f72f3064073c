#include "io/run_file.hpp"

#include <cmath>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "amoeba/version.hpp"
#include "input/format.hpp"
#include "io/diagnostics.hpp"
#include "io/h5.hpp"

namespace amoeba {
namespace {

bool is_flow_field(const std::string& name) {
  return name == "vx" || name == "vy" || name == "p";
}

// zlib level of the snapshot chunks: on the fields of a motile run level 9 is 0.3 % smaller,
// level 1 2 % larger (results/performance-motile.md); the filters cost little either way.
constexpr int kDeflateLevel = 4;

}  // namespace

const Field& snapshot_field(const State& s, const std::string& name) {
  if (name == "phi") return s.phi;
  if (name == "vx") return s.vx;
  if (name == "vy") return s.vy;
  if (name == "p") return s.p;
  for (int k = 0; k < kSpecies; ++k)
    if (name == kSpeciesNames[k]) return s.C[k];
  throw h5::Error("no field " + name);
}

void RunFile::create(const nlohmann::json& resolved_scene, const State& s,
                     const SnapshotLayout& layout) const {
  auto file = h5::open_file(path_, h5::Mode::truncate);
  const hid_t f = file.get();
  h5::write_attr(f, "format", std::string("amoeba-run/2"));
  h5::write_attr(f, "engine_version", std::string(kGitDescribe) + " (" + kBuildFlags + ")");
  h5::write_attr(f, "scene", resolved_scene.dump());
  h5::write_attr(f, "status", std::string("running"));
  h5::write_attr(f, "stop_reason", std::string());
  auto grid = h5::require_group(f, "/grid");
  h5::write_attr(grid.get(), "L", s.grid.L);
  h5::write_attr(grid.get(), "N", std::int64_t{s.grid.N});
  h5::write_attr(grid.get(), "h", s.grid.h);
  h5::write_attr(grid.get(), "eps", s.eps);
  for (const auto& c : kSeriesColumns) h5::create_rows(f, "/timeseries/" + c, {});
  h5::create_rows(f, "/snapshots/t", {});
  h5::create_rows(f, "/snapshots/origin", {2});
  const auto N = static_cast<hsize_t>(s.grid.N);
  const h5::Storage storage{layout.float32, kDeflateLevel, layout.digits};
  std::vector<std::string> not_kept;
  for (const auto& name : snapshot_field_names()) {
    if (is_flow_field(name) && !s.has_velocity()) continue;
    if (std::find(layout.fields.begin(), layout.fields.end(), name) != layout.fields.end())
      h5::create_rows(f, "/snapshots/" + name, {N, N}, storage);
    else
      not_kept.push_back(name);
  }
  // So that a reader can tell a field left out from one the run never had (no flow).
  auto snapshots = h5::open_group(f, "/snapshots");
  h5::write_attr(snapshots.get(), "not_kept", format_list(not_kept, " "));
}

void RunFile::append_series(const std::vector<std::vector<double>>& rows) const {
  if (rows.empty()) return;
  auto file = h5::open_file(path_, h5::Mode::read_write);
  std::vector<double> column(rows.size());
  for (std::size_t c = 0; c < kSeriesColumns.size(); ++c) {
    for (std::size_t r = 0; r < rows.size(); ++r) column[r] = rows[r][c];
    h5::append_rows(file.get(), "/timeseries/" + kSeriesColumns[c], rows.size(), column.data());
  }
}

void RunFile::append_snapshot(const State& s) const {
  auto file = h5::open_file(path_, h5::Mode::read_write);
  const hid_t f = file.get();
  h5::append_rows(f, "/snapshots/t", 1, &s.t);
  h5::append_rows(f, "/snapshots/origin", 1, s.origin.data());
  for (const auto& name : stored_snapshot_fields(f))
    h5::append_rows(f, "/snapshots/" + name, 1, snapshot_field(s, name).data());
}

void RunFile::set_status(const std::string& status, const std::string& reason) const {
  auto file = h5::open_file(path_, h5::Mode::read_write);
  h5::write_attr(file.get(), "status", status);
  h5::write_attr(file.get(), "stop_reason", reason);
}

void RunFile::write_effect_stats(const nlohmann::json& stats) const {
  auto file = h5::open_file(path_, h5::Mode::read_write);
  auto group = h5::require_group(file.get(), "/effects");
  for (const auto& [name, values] : stats.items()) {
    auto effect = h5::require_group(group.get(), name);
    for (const auto& [key, v] : values.items())
      if (v.is_number()) h5::write_attr(effect.get(), key, v.get<double>());
  }
}

void RunFile::write_step_stats(const nlohmann::json& summary) const {
  auto file = h5::open_file(path_, h5::Mode::read_write);
  auto group = h5::require_group(file.get(), "/steps");
  for (const auto& [key, v] : summary.items()) {
    if (v.is_number()) h5::write_attr(group.get(), key, v.get<double>());
    if (v.is_object()) {  // limited_by, stability_limited_by: steps per limiter
      auto counts = h5::require_group(group.get(), key);
      for (const auto& [name, count] : v.items())
        h5::write_attr(counts.get(), name, count.get<double>());
    }
  }
}

void RunFile::check_rows(std::size_t series_rows, std::size_t snapshot_rows, double t) const {
  auto file = h5::open_file(path_, h5::Mode::read);
  check_rows(file.get(), series_rows, snapshot_rows, t);
}

void RunFile::check_rows(hid_t f, std::size_t series_rows, std::size_t snapshot_rows,
                         double t) const {
  // Every dataset must hold the rows the checkpoint counts: a write lost on a full disk can
  // leave one column shorter than the others, and resizing it up would invent rows.
  const auto short_of = [&](const std::string& path, std::size_t rows) {
    if (h5::dims(f, path)[0] < rows)
      throw h5::Error(path_ + ": " + path + " holds fewer rows than the checkpoint says");
  };
  for (const auto& c : kSeriesColumns) short_of("/timeseries/" + c, series_rows);
  short_of("/snapshots/t", snapshot_rows);
  short_of("/snapshots/origin", snapshot_rows);
  for (const auto& name : stored_snapshot_fields(f)) short_of("/snapshots/" + name, snapshot_rows);
  // And the kept times must be those of a run that reached t: increasing, none beyond it.
  for (const std::string path : {"/timeseries/t", "/snapshots/t"}) {
    const auto times = h5::read_all(f, path);
    const std::size_t rows = path == "/snapshots/t" ? snapshot_rows : series_rows;
    for (std::size_t i = 0; i < rows; ++i)
      if (!std::isfinite(times[i]) || (i > 0 && !(times[i] > times[i - 1])) ||
          times[i] > t * (1 + 1e-12))
        throw h5::Error(path_ + ": " + path +
                        " is not the record of a run that reached the "
                        "checkpoint (damaged)");
  }
}

void RunFile::truncate(std::size_t series_rows, std::size_t snapshot_rows, double t) const {
  auto file = h5::open_file(path_, h5::Mode::read_write);
  const hid_t f = file.get();
  check_rows(f, series_rows, snapshot_rows, t);
  for (const auto& c : kSeriesColumns) h5::resize_rows(f, "/timeseries/" + c, series_rows);
  h5::resize_rows(f, "/snapshots/t", snapshot_rows);
  h5::resize_rows(f, "/snapshots/origin", snapshot_rows);
  for (const auto& name : stored_snapshot_fields(f))
    h5::resize_rows(f, "/snapshots/" + name, snapshot_rows);
}

std::size_t RunFile::series_rows() const {
  auto file = h5::open_file(path_, h5::Mode::read);
  return h5::dims(file.get(), "/timeseries/t")[0];
}

std::size_t RunFile::snapshot_rows() const {
  auto file = h5::open_file(path_, h5::Mode::read);
  return h5::dims(file.get(), "/snapshots/t")[0];
}

void RunFile::write_xdmf(const std::string& xdmf_path) const {
  auto file = h5::open_file(path_, h5::Mode::read);
  const hid_t f = file.get();
  const auto times = h5::read_all(f, "/snapshots/t");
  const auto origin = h5::read_all(f, "/snapshots/origin");
  auto grid = h5::open_group(f, "/grid");
  const auto N = h5::read_attr_int(grid.get(), "N");
  const double h = h5::read_attr_double(grid.get(), "h");
  // Precision as stored: float64 in old files and by default, float32 when the scene asks.
  std::vector<std::pair<std::string, std::size_t>> fields;
  for (const auto& name : stored_snapshot_fields(f))
    fields.emplace_back(name, h5::value_size(f, "/snapshots/" + name));
  const auto field = [&](const char* name) {
    return std::find_if(fields.begin(), fields.end(),
                        [&](const auto& kept) { return kept.first == name; });
  };
  const auto vx = field("vx"), vy = field("vy");
  const std::string h5name = std::filesystem::path(path_).filename().string();
  std::ofstream out(xdmf_path + ".tmp");
  out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
      << "<Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < times.size(); ++k) {
    // One cell thick in z (XDMF orders z y x): a 2-D mesh would land in ParaView's y-z plane
    // with x along y, where an (x, y) velocity points out of it and stream lines never start.
    out << "<Grid Name=\"snapshot" << k << "\" GridType=\"Uniform\">\n"
        << "<Time Value=\"" << times[k] << "\"/>\n"
        << "<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"2 " << N + 1 << " " << N + 1
        << "\"/>\n<Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
        << "<DataItem Dimensions=\"3\" Format=\"XML\">0 " << origin[2 * k + 1] << " "
        << origin[2 * k] << "</DataItem>\n<DataItem Dimensions=\"3\" Format=\"XML\">" << h << " "
        << h << " " << h << "</DataItem>\n</Geometry>\n";
    // Row k of /snapshots/NAME, a 1 x N x N item (the reader cuts cell data to the mesh's rank).
    const auto slab = [&](const std::string& name, std::size_t bytes) {
      const std::string type = "NumberType=\"Float\" Precision=\"" + std::to_string(bytes) + "\"";
      out << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"1 " << N << " " << N << "\" " << type
          << ">\n"
          << "<DataItem Dimensions=\"3 3\" Format=\"XML\">" << k << " 0 0 1 1 1 1 " << N << " " << N
          << "</DataItem>\n"
          << "<DataItem Dimensions=\"" << times.size() << " " << N << " " << N << "\" " << type
          << " Format=\"HDF\">" << h5name << ":/snapshots/" << name << "</DataItem>\n"
          << "</DataItem>\n";
    };
    for (const auto& [name, bytes] : fields) {
      out << "<Attribute Name=\"" << name << "\" Center=\"Cell\">\n";
      slab(name, bytes);
      out << "</Attribute>\n";
    }
    if (vx != fields.end() && vy != fields.end()) {
      // Glyphs and stream tracers want 3 components: vx, vy and a zero made from vx (the file
      // holds no zero field to point at).
      out << "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Cell\">\n"
          << "<DataItem ItemType=\"Function\" Function=\"JOIN($0, $1, 0 * $0)\" Dimensions=\"1 "
          << N << " " << N << " 3\">\n";
      slab("vx", vx->second);
      slab("vy", vy->second);
      out << "</DataItem>\n</Attribute>\n";
    }
    out << "</Grid>\n";
  }
  out << "</Grid>\n</Domain>\n</Xdmf>\n";
  out.close();
  if (!out) {  // a full disk: no torn sidecar replaces a good one
    std::error_code ec;
    std::filesystem::remove(xdmf_path + ".tmp", ec);
    throw h5::Error("cannot write " + xdmf_path);
  }
  std::filesystem::rename(xdmf_path + ".tmp", xdmf_path);
}

}  // namespace amoeba
