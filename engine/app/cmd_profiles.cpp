// `amoeba profiles make`: the named initial profiles. Each preliminary scene (frozen cell, RD
// only) is run to its settled state, its pattern measured by the analysis module, and its last
// snapshot stored as results/profiles/NAME.h5 (run-file format, one snapshot) so that motile
// scenes and sweeps start from it with "initial": {"profile": "NAME"}. A run whose measured
// pattern is not the intended one is refused: a profile named "rotation" must rotate.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "amoeba/version.hpp"
#include "analysis/analyze.hpp"
#include "analysis/input_error.hpp"
#include "app/command.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"
#include "scene/reader.hpp"
#include "scene/runner.hpp"
#include "scene/scene.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;

// The profile names; each is made from engine/scenes/profile_NAME.json and must settle into
// the rd_pattern of the same name.
constexpr const char* kProfiles[] = {"rotation", "oscillation", "polarisation"};

constexpr const char* kProfilesHelp =
    "usage: amoeba profiles make [--out DIR] [--only NAME] [--work DIR] [--quiet]\n\n"
    "Runs the preliminary scenes engine/scenes/profile_NAME.json (NAME = rotation, oscillation,\n"
    "polarisation: frozen circular cell, reaction-diffusion only) to their settled state,\n"
    "measures the pattern and period over the last 1000 s with the analysis module, and stores\n"
    "the last snapshot as DIR/NAME.h5 (run-file format, schemas/run-file.md, one snapshot;\n"
    "root attributes pattern, period (s, 0 for polarisation), total_gtpase = integral of\n"
    "s + a + c, total_inhibitor = integral of in + c). A scene then starts from it with\n"
    "\"initial\": {\"profile\": \"NAME\"}.\n\n"
    "  --out DIR    where profiles go (default: $AMOEBA_PROFILES, else results/profiles)\n"
    "  --only NAME  make one profile\n"
    "  --work DIR   keep the full runs in DIR/NAME (default: a temporary directory, removed)\n"
    "  --quiet      no progress on stderr\n\n"
    "A run whose measured pattern is not NAME is not stored. exit codes: 0 all stored, 1 a run\n"
    "failed or settled into another pattern, 2 invalid arguments.\n";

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

// The last snapshot of a run file as a State (t, origin, phi and the species).
void load_last_snapshot(const std::string& run_path, State& s) {
  auto file = h5::open_file(run_path, h5::Mode::read);
  const hid_t f = file.get();
  const hsize_t last = h5::dims(f, "/snapshots/t")[0] - 1;
  s.t = h5::read_row(f, "/snapshots/t", last)[0];
  const auto origin = h5::read_row(f, "/snapshots/origin", last);
  s.origin = {origin[0], origin[1]};
  auto load = [&](const std::string& name, Field& into) {
    const auto values = h5::read_row(f, "/snapshots/" + name, last);
    std::copy(values.begin(), values.end(), into.data());
  };
  load("phi", s.phi);
  for (int k = 0; k < kSpecies; ++k) load(std::string(kSpeciesNames[k]), s.C[k]);
  s.phi_changed();
}

Totals protein_totals(const State& s) {
  Totals t;
  const double cell = s.grid.h * s.grid.h;
  for (std::size_t i = 0; i < s.phi.size(); ++i) {
    t.gtpase += (s.C[kS][i] + s.C[kA][i] + s.C[kC][i]) * cell;
    t.inhibitor += (s.C[kIn][i] + s.C[kC][i]) * cell;
  }
  return t;
}

// Writes DIR/NAME.h5 through a temporary name, so a profile on disk is always whole.
void store_profile(const std::string& path, const nlohmann::json& scene, const State& s,
                   const analysis::RdPattern& rd) {
  const std::string tmp = path + ".tmp";
  const RunFile profile(tmp);
  profile.create(scene, s);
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
  const fs::path scene_path =
      fs::path(kSourceDir) / "engine" / "scenes" / ("profile_" + name + ".json");
  const fs::path run_dir = work / name;
  fs::remove_all(run_dir);
  if (!o.quiet) std::fprintf(stderr, "profile %s: running %s\n", name.c_str(), scene_path.c_str());
  const int code = run_scene({scene_path.string(), run_dir.string(), false, o.quiet});
  if (code != kExitOk) {
    std::fprintf(stderr, "profile %s: the run stopped (exit %d); nothing stored\n", name.c_str(),
                 code);
    return code == kExitBadInput ? kExitBadInput : kExitFailure;
  }
  const std::string run_path = (run_dir / "run.h5").string();
  const analysis::AnalysisResult result = analysis::analyze_run(run_path);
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
  const fs::path work = temporary ? fs::temp_directory_path() /
                                        ("amoeba-profiles-" + std::to_string(::getpid()))
                                  : fs::path(o.work);
  int worst = kExitOk;
  try {
    for (const char* name : kProfiles)
      if (o.only.empty() || o.only == name) worst = std::max(worst, make_profile(name, o, work));
  } catch (const InputError& e) {
    std::fprintf(stderr, "amoeba profiles: %s\n", e.what());
    worst = kExitBadInput;
  } catch (const analysis::InputError& e) {
    std::fprintf(stderr, "amoeba profiles: cannot analyse the run: %s\n", e.what());
    worst = kExitFailure;
  } catch (const std::exception& e) {  // h5::Error, filesystem_error
    std::fprintf(stderr, "amoeba profiles: %s\n", e.what());
    worst = kExitFailure;
  }
  if (temporary) fs::remove_all(work);
  return worst;
}

int cmd_profiles(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "make") != 0) {
    const bool help = argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"));
    std::fputs(kProfilesHelp, help ? stdout : stderr);
    return help ? kExitOk : kExitBadInput;
  }
  MakeOptions o;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kProfilesHelp, stdout);
      return kExitOk;
    } else if (arg == "--quiet" || arg == "-q") {
      o.quiet = true;
    } else if ((arg == "--out" || arg == "--only" || arg == "--work") && i + 1 < argc) {
      (arg == "--out" ? o.out : arg == "--only" ? o.only : o.work) = argv[++i];
    } else {
      std::fprintf(stderr, "amoeba profiles make: unexpected argument %s (see --help)\n",
                   arg.c_str());
      return kExitBadInput;
    }
  }
  if (!o.only.empty() && std::find(std::begin(kProfiles), std::end(kProfiles), o.only) ==
                             std::end(kProfiles)) {
    std::fprintf(stderr,
                 "amoeba profiles make: --only must be rotation, oscillation or polarisation, "
                 "got \"%s\"\n",
                 o.only.c_str());
    return kExitBadInput;
  }
  return make_profiles(o);
}

}  // namespace

Command profiles_command() {
  return {"profiles", "make the named initial profiles (settled RD patterns)", cmd_profiles};
}

}  // namespace amoeba
