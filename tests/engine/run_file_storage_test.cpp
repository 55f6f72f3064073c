// How a run file stores its snapshots (schemas/run-file.md): one compressed chunk per field
// and snapshot, float32 when the scene asks, only the fields it keeps; and the old layout
// (format amoeba-run/1: uncompressed float64), which every reader still reads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/h5.hpp"
#include "io/run_file.hpp"
#include "io/snapshot.hpp"
#include "scene_fixture.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kN = 16;

// A state with every field (velocity included) holding smooth values with full mantissas.
void fill(State& s, double phase) {
  s.require_velocity();
  std::vector<Field*> fields{&s.phi, &s.vx, &s.vy, &s.p};
  for (auto& c : s.C) fields.push_back(&c);
  for (std::size_t k = 0; k < fields.size(); ++k)
    for (int iy = 0; iy < kN; ++iy)
      for (int ix = 0; ix < kN; ++ix)
        (*fields[k])[s.grid.index(ix, iy)] =
            std::sin(0.37 * ix + 0.11 * static_cast<double>(k) + phase) * std::cos(0.23 * iy) +
            1.0 / 3.0;
  s.origin = {phase, -phase};
}

SnapshotLayout kept(std::vector<std::string> fields, bool float32) {
  SnapshotLayout layout;
  layout.fields = std::move(fields);
  layout.float32 = float32;
  return layout;
}

// What the shipped sweeps keep.
const std::vector<std::string> kSweepFields{"phi", "a", "vx", "vy"};

// Writes `snapshots` snapshots of a filled state with `layout`; returns the states' phases.
std::vector<double> write_run(const std::string& path, const SnapshotLayout& layout,
                              int snapshots = 3) {
  State s(Grid(kN, 16.0), 1.0);
  fill(s, 0);
  const RunFile file(path);
  file.create(json{{"test", true}}, s, layout);
  std::vector<double> phases;
  for (int i = 0; i < snapshots; ++i) {
    phases.push_back(0.1 * i);
    fill(s, phases.back());
    s.t = i;
    file.append_snapshot(s);
  }
  return phases;
}

int filters_of(hid_t f, const std::string& path) {
  h5::Handle dset(H5Dopen2(f, path.c_str(), H5P_DEFAULT), H5Dclose);
  h5::Handle dcpl(H5Dget_create_plist(dset.get()), H5Pclose);
  return H5Pget_nfilters(dcpl.get());
}

TEST(RunFileStorage, CompressedSnapshotsReadBackExactly) {
  ASSERT_TRUE(h5::compression_available());
  const fs::path dir = testing::scratch_dir("storage-exact");
  const std::string path = (dir / "run.h5").string();
  const auto phases = write_run(path, SnapshotLayout{});
  auto f = h5::open_file(path, h5::Mode::read);
  EXPECT_EQ(h5::read_attr_string(f.get(), "format"), "amoeba-run/2");
  EXPECT_EQ(stored_snapshot_fields(f.get()), snapshot_field_names());
  State expected(Grid(kN, 16.0), 1.0);
  for (const auto& name : snapshot_field_names()) {
    const std::string p = "/snapshots/" + name;
    EXPECT_EQ(filters_of(f.get(), p), 2) << p << ": shuffle and deflate";
    EXPECT_EQ(h5::value_size(f.get(), p), 8u) << p;
    for (std::size_t i = 0; i < phases.size(); ++i) {
      fill(expected, phases[i]);
      const auto row = h5::read_row(f.get(), p, i);
      const Field& want = snapshot_field(expected, name);
      ASSERT_EQ(row.size(), want.size());
      EXPECT_EQ(0, std::memcmp(row.data(), want.data(), row.size() * sizeof(double)))
          << p << " row " << i << " is not bit for bit";
    }
  }
  EXPECT_EQ(filters_of(f.get(), "/snapshots/t"), 0) << "the small series stay uncompressed";
  fs::remove_all(dir);
}

TEST(RunFileStorage, Float32FieldsAreTheFloat64ValuesRoundedOnce) {
  const fs::path dir = testing::scratch_dir("storage-float32");
  const std::string path = (dir / "run.h5").string();
  const auto phases = write_run(path, kept(snapshot_field_names(), true));
  auto f = h5::open_file(path, h5::Mode::read);
  State expected(Grid(kN, 16.0), 1.0);
  for (const auto& name : snapshot_field_names()) {
    const std::string p = "/snapshots/" + name;
    EXPECT_EQ(h5::value_size(f.get(), p), 4u) << p;
    fill(expected, phases.back());
    const auto row = h5::read_row(f.get(), p, phases.size() - 1);
    const Field& want = snapshot_field(expected, name);
    for (std::size_t i = 0; i < row.size(); ++i)
      ASSERT_EQ(row[i], static_cast<double>(static_cast<float>(want[i]))) << p << " at " << i;
  }
  // Times, origins and the series keep every bit.
  EXPECT_EQ(h5::value_size(f.get(), "/snapshots/t"), 8u);
  EXPECT_EQ(h5::value_size(f.get(), "/snapshots/origin"), 8u);
  EXPECT_EQ(h5::read_row(f.get(), "/snapshots/origin", 2)[0], phases[2]);
  fs::remove_all(dir);
}

TEST(RunFileStorage, DigitsKeepEveryValueWithinAUnitOfTheLastPlaceInFewerBytes) {
  ASSERT_TRUE(h5::filter_available(H5Z_FILTER_SCALEOFFSET));
  const fs::path dir = testing::scratch_dir("storage-digits");
  const std::string exact = (dir / "exact.h5").string(), rounded = (dir / "rounded.h5").string();
  write_run(exact, kept(snapshot_field_names(), true), 8);
  auto layout = kept(snapshot_field_names(), true);
  layout.digits = 3;
  const auto phases = write_run(rounded, layout, 8);
  {
    auto f = h5::open_file(rounded, h5::Mode::read);
    State expected(Grid(kN, 16.0), 1.0);
    for (const auto& name : snapshot_field_names()) {
      const std::string p = "/snapshots/" + name;
      EXPECT_EQ(filters_of(f.get(), p), 2) << p << ": scale-offset and deflate";
      for (std::size_t r = 0; r < phases.size(); ++r) {
        fill(expected, phases[r]);
        const auto row = h5::read_row(f.get(), p, r);
        const Field& want = snapshot_field(expected, name);
        double worst = 0;
        for (std::size_t i = 0; i < row.size(); ++i)
          worst = std::max(worst, std::abs(row[i] - static_cast<float>(want[i])));
        // HDF5's D-scaling rounds after subtracting the chunk's minimum in float arithmetic:
        // within one unit of the third place (observed up to 0.92 of it), not half of one.
        EXPECT_LT(worst, 1e-3) << p << " row " << r;
        EXPECT_GT(worst, 0.0) << p << ": no rounding at all";
      }
    }
  }
  EXPECT_LT(fs::file_size(rounded), fs::file_size(exact));
  fs::remove_all(dir);
}

TEST(RunFileStorage, KeptFieldsOnlyAndTheXdmfSaysThePrecision) {
  const fs::path dir = testing::scratch_dir("storage-kept");
  const std::string path = (dir / "run.h5").string();
  write_run(path, kept(kSweepFields, true), 2);
  const RunFile file(path);
  {
    auto f = h5::open_file(path, h5::Mode::read);
    EXPECT_EQ(stored_snapshot_fields(f.get()), kSweepFields);
    h5::Handle snapshots = h5::open_group(f.get(), "/snapshots");
    EXPECT_EQ(h5::read_attr_string(snapshots.get(), "not_kept"), "c s in p");
  }
  const auto xdmf = [&](const std::string& name) {
    file.write_xdmf((dir / name).string());
    std::stringstream text;
    text << std::ifstream(dir / name).rdbuf();
    return text.str();
  };
  const auto count = [](const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = 0; (p = text.find(what, p)) != std::string::npos; ++p) ++n;
    return n;
  };
  const std::string x32 = xdmf("run.xdmf");
  // Each kept field of each snapshot, and vx and vy again in the velocity vector: the
  // hyperslab and the HDF item it cuts from.
  EXPECT_EQ(count(x32, "Precision=\"4\""), 2u * 2u * (4u + 2u)) << x32;
  EXPECT_EQ(count(x32, "Precision=\"8\""), 0u);
  EXPECT_EQ(count(x32, ":/snapshots/c<"), 0u);
  EXPECT_EQ(count(x32, "<Attribute Name=\"velocity\" AttributeType=\"Vector\""), 2u);
  write_run(path, SnapshotLayout{}, 2);
  const std::string x64 = xdmf("run64.xdmf");
  EXPECT_EQ(count(x64, "Precision=\"8\""), 2u * 2u * (snapshot_field_names().size() + 2));
  // Without vx (or vy) there is no vector to make.
  write_run(path, kept({"phi", "a", "vy"}, true), 2);
  EXPECT_EQ(count(xdmf("novx.xdmf"), "velocity"), 0u);
  fs::remove_all(dir);
}

// The layout every run file had before compression: what `amoeba run` wrote up to format 1.
void write_old_format(const std::string& path, const State& s, int snapshots) {
  auto file = h5::open_file(path, h5::Mode::truncate);
  const hid_t f = file.get();
  h5::write_attr(f, "format", std::string("amoeba-run/1"));
  h5::write_attr(f, "scene", std::string("{}"));
  h5::write_attr(f, "status", std::string("finished"));
  auto grid = h5::require_group(f, "/grid");
  h5::write_attr(grid.get(), "L", s.grid.L);
  h5::write_attr(grid.get(), "N", std::int64_t{s.grid.N});
  h5::write_attr(grid.get(), "h", s.grid.h);
  h5::write_attr(grid.get(), "eps", s.eps);
  h5::create_rows(f, "/snapshots/t", {});
  h5::create_rows(f, "/snapshots/origin", {2});
  const auto N = static_cast<hsize_t>(s.grid.N);
  for (const auto& name : snapshot_field_names()) h5::create_rows(f, "/snapshots/" + name, {N, N});
  for (int i = 0; i < snapshots; ++i) {
    const double t = i;
    h5::append_rows(f, "/snapshots/t", 1, &t);
    h5::append_rows(f, "/snapshots/origin", 1, s.origin.data());
    for (const auto& name : snapshot_field_names())
      h5::append_rows(f, "/snapshots/" + name, 1, snapshot_field(s, name).data());
  }
}

TEST(RunFileStorage, OldUncompressedFloat64FilesStillRead) {
  const fs::path dir = testing::scratch_dir("storage-old");
  const std::string path = (dir / "old.h5").string();
  State s(Grid(kN, 16.0), 1.0);
  fill(s, 0.7);
  write_old_format(path, s, 2);
  {
    auto f = h5::open_file(path, h5::Mode::read);
    ASSERT_EQ(filters_of(f.get(), "/snapshots/phi"), 0) << "the old layout is uncompressed";
  }
  const StoredSnapshot last = read_last_snapshot(path);
  EXPECT_EQ(last.N, kN);
  EXPECT_EQ(last.t, 1.0);
  EXPECT_EQ(0, std::memcmp(last.phi.data(), s.phi.data(), s.phi.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(last.C[kInhibitor].data(), s.C[kInhibitor].data(),
                           s.phi.size() * sizeof(double)));
  // A resumed old run goes on in the layout it has; its sidecar says float64.
  const RunFile file(path);
  s.t = 2;
  file.append_snapshot(s);
  EXPECT_EQ(file.snapshot_rows(), 3u);
  file.write_xdmf((dir / "old.xdmf").string());
  std::stringstream xdmf;
  xdmf << std::ifstream(dir / "old.xdmf").rdbuf();
  EXPECT_EQ(xdmf.str().find("Precision=\"4\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(RunFileStorage, AStartNeedsEveryFieldAndNamesTheMissingOne) {
  const fs::path dir = testing::scratch_dir("storage-start");
  const std::string reduced = (dir / "reduced.h5").string();
  write_run(reduced, kept(kSweepFields, false), 1);
  try {
    read_last_snapshot(reduced);
    FAIL() << "a file without c cannot start a run";
  } catch (const h5::Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no snapshots of c"), std::string::npos) << e.what();
  }
  // Through the scene: exit 2 and one line naming the key and the rule, nothing written.
  json scene = testing::preliminary_scene();
  scene["domain"]["N"] = kN * 2;
  scene["initial"] = {{"file", reduced}};
  const auto r = testing::run_amoeba({"run", testing::write_json(dir / "s.json", scene), "--out",
                                      (dir / "out").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("scene.initial.file: '" + reduced +
                          "' has no snapshots of c (a start "
                          "needs phi, a, c, s, in; the run kept output.fields phi, a, vx, vy)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace amoeba
