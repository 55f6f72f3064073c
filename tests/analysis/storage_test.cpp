// Run files of either layout analyse alike: the old one (every field, uncompressed float64)
// and what the sweeps write (phi, a, vx, vy as compressed float32) give the same class and
// the same metrics to float32 rounding; a field the analysis or a plot needs and the file does
// not hold is named, with exit 2 from the commands.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analyze.hpp"
#include "analysis/run_reader.hpp"
#include "analysis/synthetic_run.hpp"
#include "common/amoeba_process.hpp"
#include "input/input_error.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::Box;
using synthetic::Cell;
using synthetic::Frame;

const Box kBox{30, 48};

// A circular runner (every feature well conditioned: a straight one has a turning rate of
// round-off, whose cv float32 changes at 1e-4) with a spinning flow inside it, so that the
// flow metrics are not zero.
std::string write(const std::string& name, const synthetic::Layout& layout) {
  const double radius = 10, omega = 2 * synthetic::kPi / 400, spin = 0.004;
  const auto velocity = [=](double t) {
    return Vec2(-radius * omega * std::sin(omega * t), radius * omega * std::cos(omega * t));
  };
  const synthetic::Program p{velocity, [=](double t) { return omega * t + synthetic::kPi / 2; },
                             [](double) { return 1.0; }};
  const synthetic::FlowField flow = [=](const Frame& f, const Vec2& d) -> Vec2 {
    return velocity(f.t) + spin * Vec2(-d.y(), d.x());
  };
  const std::string path = synthetic::temp_path(name);
  synthetic::write_run(path, kBox, {4, 1.3, 2},
                       synthetic::run_program(p, {radius, 0}, true, kBox, 10, 1200), "finished",
                       flow, layout);
  return path;
}

const synthetic::Layout kSweepLayout{{"phi", "a", "vx", "vy"}, {true, 4}};

// float32 keeps 24 bits; the cortex weight 4 phi (1 - phi) cancels some of them where phi is
// near 1, so the RD period moves by 2.3e-6 of itself here, every other metric by under 1e-6
// (engine runs: at most 2.2e-6, results/performance-motile.md).
constexpr double kTolerance = 1e-5;

void expect_close(const nlohmann::json& full, const nlohmann::json& reduced,
                  const std::string& where) {
  if (full.is_object()) {
    for (const auto& [key, value] : full.items())
      expect_close(value, reduced.at(key), where + "." + key);
  } else if (full.is_array() && reduced.is_array() && full.size() == reduced.size()) {
    for (std::size_t i = 0; i < full.size(); ++i)
      expect_close(full[i], reduced[i], where + "[" + std::to_string(i) + "]");
  } else if (full.is_number_float()) {
    EXPECT_NEAR(reduced.get<double>(), full.get<double>(),
                kTolerance * (1 + std::abs(full.get<double>())))
        << where;
  } else {
    EXPECT_EQ(reduced, full) << where;
  }
}

TEST(Storage, KeptFieldsInFloat32AnalyseAsTheFullFile) {
  const nlohmann::json full = analyze_run(write("storage_full", {})).to_json();
  EXPECT_EQ(full.at("motility_class"), "circular_runner");
  const nlohmann::json reduced = analyze_run(write("storage_reduced", kSweepLayout)).to_json();
  ASSERT_FALSE(full.at("metrics").at("cortical_flow").is_null());
  EXPECT_EQ(reduced.at("motility_class"), full.at("motility_class"));
  EXPECT_EQ(reduced.at("shape"), full.at("shape"));
  EXPECT_EQ(reduced.at("rd_pattern"), full.at("rd_pattern"));
  // The class and the metrics the sweep stores; the classifier's raw features include
  // quantities such as a dip ratio of a patch that never reverses, ill-conditioned here.
  for (const char* key : {"margin", "metrics", "window", "rd_period"})
    expect_close(full.at(key), reduced.at(key), key);
  EXPECT_EQ(reduced.at("features").at("shape_counts"), full.at("features").at("shape_counts"));
}

TEST(Storage, AFieldTheAnalysisNeedsIsNamed) {
  const std::string path = write("storage_no_a", {{"phi", "vx", "vy"}, {true, 4}});
  try {
    RunReader reader(path);
    FAIL() << "a file without a cannot be analysed";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "run file has no /snapshots/a (the run did not keep it: "
                 "output.fields phi, vx, vy)");
  }
  const auto r = testing::run_amoeba({"analyze", path});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.err.find("/snapshots/a (the run did not keep it"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Storage, TheFlowPlotNamesAVelocityTheRunDidNotKeep) {
  const std::string path = write("storage_no_flow", {{"phi", "a"}, {true, 4}});
  // The analysis does without: the flow metrics are left out.
  const AnalysisResult a = analyze_run(path);
  EXPECT_FALSE(a.metrics.cortical_flow.has_value());
  const std::string png = synthetic::temp_path("storage_flow") + ".png";
  const auto r = testing::run_amoeba({"plot", "flow", path, "-o", png});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.err.find("has no /snapshots/vx (the run did not keep it: output.fields phi, a)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace amoeba::analysis
