// `amoeba profiles make`: the named initial profiles. Each preliminary scene (frozen cell, RD
// only) is run to its settled state, its pattern measured by the analysis module, and its last
// snapshot stored as results/profiles/NAME.h5 (run-file format, one snapshot) so that motile
// scenes and sweeps start from it with "initial": {"profile": "NAME"}. A run whose measured
// pattern is not the intended one is refused: a profile named "rotation" must rotate.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/analyze.hpp"
#include "cli/command.hpp"
#include "cli/command_line.hpp"
#include "cli/guarded.hpp"
#include "input/input_error.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"
#include "io/snapshot.hpp"
#include "scene/data_dirs.hpp"
#include "scene/reader.hpp"
#include "scene/runner.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;

// The profile names; each is made from engine/scenes/profile_NAME.json and must settle into
// the rd_pattern of the same name.
constexpr const char* kProfiles[] = {"rotation", "oscillation", "polarisation"};

constexpr const char* kProfilesDescription =
    "amoeba profiles make [--out DIR] [--only NAME] [--work DIR] [--quiet]\n\n"
    "Runs the preliminary scenes profile_NAME.json (NAME = rotation, oscillation, polarisation:\n"
    "frozen circular cell, reaction-diffusion only; shipped in engine/scenes, installed in\n"
    "share/amoeba/scenes) to their settled state, measures the pattern and period over the last\n"
    "1000 s with the analysis module, and stores the last snapshot as DIR/NAME.h5 (run-file\n"
    "format, schemas/run-file.md, one snapshot; root attributes pattern, period (s, 0 for\n"
    "polarisation), total_gtpase = integral of s + a + c, total_inhibitor = integral of in + c).\n"
    "A scene then starts from it with \"initial\": {\"profile\": \"NAME\"}.";

constexpr const char* kProfilesFooter =
    "A run whose measured pattern is not NAME is not stored. exit codes: 0 all stored, 1 a run\n"
    "failed or settled into another pattern, 2 invalid arguments.";

struct MakeOptions {
  std::string out = profiles_dir();
  std::string only;
  std::string work;
  bool quiet = false;
};

struct Totals {
  double gtpase = 0;     // integral of s + a + c
  double inhibitor = 0;  // integral of in + c
};

// The last snapshot of a run as a State (t, origin, phi and the species), on the run's grid.
void load_last_snapshot(const std::string& run_path, State& s) {
  StoredSnapshot stored = read_last_snapshot(run_path);
  s.t = stored.t;
  s.origin = stored.origin;
  std::copy(stored.phi.begin(), stored.phi.end(), s.phi.data());
  for (int k = 0; k < kSpecies; ++k)
    std::copy(stored.C[k].begin(), stored.C[k].end(), s.C[k].data());
  s.phi_changed();
}

Totals protein_totals(const State& s) {
  Totals t;
  const double cell = s.grid.h * s.grid.h;
  for (std::size_t i = 0; i < s.phi.size(); ++i) {
    t.gtpase += (s.C[kSubstrate][i] + s.C[kActivator][i] + s.C[kComplex][i]) * cell;
    t.inhibitor += (s.C[kInhibitor][i] + s.C[kComplex][i]) * cell;
  }
  return t;
}

// Writes DIR/NAME.h5 through a temporary name, so a profile on disk is always whole.
void store_profile(const std::string& path, const nlohmann::json& scene, const State& s,
                   const analysis::RdPattern& rd) {
  const std::string tmp = path + ".tmp";
  const RunFile profile(tmp);
  // Every field in float64, whatever the scene's output says: a start loads it bit for bit.
  profile.create(scene, s, SnapshotLayout{});
  profile.append_snapshot(s);
  profile.set_status("finished", "");
  {
    auto file = h5::open_file(tmp, h5::Mode::read_write);
    const Totals totals = protein_totals(s);
    h5::write_attr(file.get(), "pattern", rd.kind);
    h5::write_attr(file.get(), "period", rd.period.value_or(0.0));
    h5::write_attr(file.get(), "total_gtpase", totals.gtpase);
    h5::write_attr(file.get(), "total_inhibitor", totals.inhibitor);
  }
  fs::rename(tmp, path);
}

// Runs one preliminary scene and stores its profile; returns an exit code.
int make_profile(const std::string& name, const MakeOptions& o, const fs::path& work) {
  const fs::path scene_path = fs::path(scenes_dir()) / ("profile_" + name + ".json");
  const fs::path run_dir = work / name;
  fs::remove_all(run_dir);
  if (!o.quiet) std::fprintf(stderr, "profile %s: running %s\n", name.c_str(), scene_path.c_str());
  const int code = run_scene({scene_path.string(), run_dir.string(), false, o.quiet, {}});
  if (code != kExitOk) {
    std::fprintf(stderr, "profile %s: the run stopped (exit %d); nothing stored\n", name.c_str(),
                 code);
    return code == kExitBadInput ? kExitBadInput : kExitFailure;
  }
  const std::string run_path = (run_dir / "run.h5").string();
  analysis::AnalysisResult result;
  try {
    result = analysis::analyze_run(run_path);
  } catch (const InputError& e) {  // the run we just made, not the user's input
    std::fprintf(stderr, "amoeba profiles: cannot analyse the run: %s\n", e.what());
    return kExitFailure;
  }
  const analysis::RdPattern& rd = result.rd;
  if (rd.kind != name) {
    std::fprintf(stderr,
                 "profile %s: the run settled into pattern \"%s\" (margin %.3g over %.0f-%.0f s), "
                 "not \"%s\"; not stored (adjust %s)\n",
                 name.c_str(), rd.kind.c_str(), rd.margin, result.t0, result.t1, name.c_str(),
                 scene_path.c_str());
    return kExitFailure;
  }
  const Scene scene = load_scene_file((run_dir / "scene.json").string());
  State state(scene.grid, scene.eps);
  load_last_snapshot(run_path, state);
  fs::create_directories(o.out);
  const std::string path = (fs::path(o.out) / (name + ".h5")).string();
  store_profile(path, scene.resolved, state, rd);
  std::printf("%-13s %-13s period %7.1f s  mean |P| %.3f  t = %.0f s  -> %s\n", name.c_str(),
              rd.kind.c_str(), rd.period.value_or(0.0), rd.features.mean_magnitude, state.t,
              path.c_str());
  return kExitOk;
}

int make_profiles(const MakeOptions& o) {
  const bool temporary = o.work.empty();
  const fs::path work =
      temporary ? fs::temp_directory_path() / ("amoeba-profiles-" + std::to_string(::getpid()))
                : fs::path(o.work);
  const int worst = guarded(
      "amoeba profiles",
      [&] {
        int code = kExitOk;
        for (const char* name : kProfiles)
          if (o.only.empty() || o.only == name) code = std::max(code, make_profile(name, o, work));
        return code;
      },
      "amoeba profiles: ");
  if (temporary) fs::remove_all(work);
  return worst;
}

int cmd_profiles(int argc, char** argv) {
  MakeOptions o;
  CLI::App app(kProfilesDescription, "amoeba profiles");
  app.footer(kProfilesFooter);
  app.require_subcommand(1);
  CLI::App* make = app.add_subcommand("make", "make the named initial profiles");
  make->add_option("--out", o.out,
                   "where profiles go (default: $AMOEBA_PROFILES, else "
                   "share/amoeba/profiles)")
      ->type_name("DIR");
  make->add_option("--only", o.only, "make one profile")
      ->type_name("NAME")
      ->check(CLI::Validator(
          [](const std::string& name) -> std::string {
            for (const char* p : kProfiles)
              if (name == p) return "";
            return "must be rotation, oscillation or polarisation, got \"" + name + "\"";
          },
          "NAME"));
  make->add_option("--work", o.work,
                   "keep the full runs in DIR/NAME (default: a temporary "
                   "directory, removed)")
      ->type_name("DIR");
  make->add_flag("-q,--quiet", o.quiet, "no progress on stderr");
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  return make_profiles(o);
}

}  // namespace

Command profiles_command() {
  return {"profiles", "make the named initial profiles (settled RD patterns)", cmd_profiles};
}

}  // namespace amoeba
