// Bad input gives InputError or h5::Error with a clear message (or a correct result), never
// a crash: empty and too-short series, NaN, missing datasets, unstable runs, box crossings.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "analysis/analyze.hpp"
#include "input/input_error.hpp"
#include "analysis/synthetic_run.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::Box;
using synthetic::Cell;
using synthetic::Frame;

const Box kBox{24, 32};
const Cell kCell{3, 1, 2};

std::vector<Frame> straight_frames(int count, double speed, bool co_moving) {
  std::vector<Frame> frames;
  for (int k = 0; k < count; ++k) {
    Frame f;
    f.t = 10.0 * k;
    f.centre = Vec2(4 + speed * f.t, 7 + 0.5 * speed * f.t);
    if (co_moving) f.origin = Vec2(std::floor(f.centre.x() / 6) * 6, 0);  // jumps by 6 um
    frames.push_back(f);
  }
  return frames;
}

template <class E>
std::string error_of(const std::string& path) {
  try {
    analyze_run(path);
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

TEST(Robustness, EmptySnapshotSeries) {
  const std::string path = synthetic::temp_path("empty");
  synthetic::write_run(path, kBox, kCell, {});
  EXPECT_NE(error_of<InputError>(path).find("0 snapshots"), std::string::npos);
}

TEST(Robustness, TooShortSeries) {
  const std::string path = synthetic::temp_path("short");
  synthetic::write_run(path, kBox, kCell, straight_frames(3, 0.1, false));
  EXPECT_NE(error_of<InputError>(path).find("3 snapshots"), std::string::npos);
}

TEST(Robustness, NaNInPhi) {
  const std::string path = synthetic::temp_path("nan");
  synthetic::write_run(path, kBox, kCell, straight_frames(20, 0.1, false));
  {
    h5::Handle file = h5::open_file(path, h5::Mode::read_write);
    std::vector<double> phi = h5::read_all(file.get(), "/snapshots/phi");
    phi[15 * kBox.N * kBox.N + 40] = std::nan("");
    h5::write_array(file.get(), "/snapshots/phi", {20, 32, 32}, phi.data());
  }
  EXPECT_NE(error_of<InputError>(path).find("non-finite value in /snapshots/phi"),
            std::string::npos);
}

// Found by fuzzing: finite but huge phi overflowed the moment sums, the NaN centre became a
// negative bin index in cortex_profile, and `amoeba analyze` died on SIGSEGV.
TEST(Robustness, HugeFinitePhiIsAnInputError) {
  const std::string path = synthetic::temp_path("hugephi");
  synthetic::write_run(path, kBox, kCell, straight_frames(20, 0.1, false));
  {
    h5::Handle file = h5::open_file(path, h5::Mode::read_write);
    std::vector<double> phi = h5::read_all(file.get(), "/snapshots/phi");
    phi[15 * kBox.N * kBox.N + 40] = 1e308;
    phi[15 * kBox.N * kBox.N + 41] = 1e308;
    h5::write_array(file.get(), "/snapshots/phi", {20, 32, 32}, phi.data());
  }
  EXPECT_NE(error_of<InputError>(path).find("phi has no finite centre of mass"), std::string::npos);
}

// Found by fuzzing valid HDF5 files (fuzz_run_values): a status or stop reason that is not UTF-8
// reached the analysis' JSON, whose writer threw, and `amoeba analyze` exited 1 ("unexpected
// error") instead of 2 naming the attribute.
TEST(Robustness, TextAttributesThatAreNotUtf8AreAnInputError) {
  for (const char* name : {"status", "stop_reason"}) {
    const std::string path = synthetic::temp_path(std::string("utf8-") + name);
    synthetic::write_run(path, kBox, kCell, straight_frames(20, 0.1, false));
    {
      h5::Handle file = h5::open_file(path, h5::Mode::read_write);
      h5::write_attr(file.get(), name, std::string("fin\xffished"));
    }
    EXPECT_EQ(error_of<InputError>(path),
              std::string("run file attribute ") + name + ": not UTF-8 text");
  }
}

TEST(Robustness, UnstableRunIsAnalysedUpToItsLastFiniteSnapshot) {
  const std::string path = synthetic::temp_path("unstable");
  synthetic::write_run(path, kBox, kCell, straight_frames(20, 0.1, false), "unstable");
  {
    h5::Handle file = h5::open_file(path, h5::Mode::read_write);
    std::vector<double> phi = h5::read_all(file.get(), "/snapshots/phi");
    for (std::size_t i = 18 * 32 * 32; i < phi.size(); ++i) phi[i] = std::nan("");
    h5::write_array(file.get(), "/snapshots/phi", {20, 32, 32}, phi.data());
  }
  const AnalysisResult r = analyze_run(path);
  EXPECT_EQ(r.status, "unstable");
  EXPECT_EQ(r.dropped_snapshots, 2u);
  EXPECT_DOUBLE_EQ(r.t1, 170);
  EXPECT_EQ(r.to_json().at("status"), "unstable");
}

TEST(Robustness, MissingDataset) {
  const std::string path = synthetic::temp_path("missing");
  synthetic::write_run(path, kBox, kCell, straight_frames(20, 0.1, false));
  {
    h5::Handle file = h5::open_file(path, h5::Mode::read_write);
    H5Ldelete(file.get(), "/snapshots/a", H5P_DEFAULT);
  }
  EXPECT_NE(error_of<InputError>(path).find("/snapshots/a"), std::string::npos);
}

TEST(Robustness, GarbageFileIsAnHdf5Error) {
  const std::string path = synthetic::temp_path("garbage");
  std::ofstream(path) << "not an HDF5 file\n";
  EXPECT_NE(error_of<h5::Error>(path).find("cannot open file"), std::string::npos);
}

TEST(Robustness, ManyBoxCrossingsGiveTheTrueTrajectory) {
  // 0.9 um/s over 990 s: ~37 box lengths in x, in a fixed box and in a jumping co-moving box.
  for (bool co_moving : {false, true}) {
    const std::string path = synthetic::temp_path(co_moving ? "crossing_moving" : "crossing_fixed");
    const auto frames = straight_frames(100, 0.9, co_moving);
    synthetic::write_run(path, kBox, kCell, frames);
    const AnalysisResult r = analyze_run(path);
    const double truth = (frames.back().centre - frames.front().centre).norm();
    EXPECT_NEAR(r.metrics.net_displacement, truth, 1e-6 * truth);
    EXPECT_NEAR(r.metrics.path_length, truth, 1e-6 * truth);
    EXPECT_NEAR(r.metrics.mean_speed, 0.9 * std::sqrt(1.25), 1e-6);
    EXPECT_EQ(r.classification.motility_class, "persistent_runner");
  }
}

TEST(Robustness, NonPositiveWindowIsRejected) {
  const std::string path = synthetic::temp_path("window_zero");
  synthetic::write_run(path, kBox, kCell, straight_frames(20, 0.1, false));
  Thresholds th;
  th.window = 0;
  EXPECT_THROW(analyze_run(path, th), InputError);
}

}  // namespace
}  // namespace amoeba::analysis
