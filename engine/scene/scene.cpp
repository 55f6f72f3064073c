#include "scene/scene.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "amoeba/version.hpp"
#include "input/json_parse.hpp"
#include "io/h5.hpp"
#include "scene/preset.hpp"
#include "scene/reader.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;

int species_index(const Reader& r, const std::string& key, const std::string& name) {
  for (int i = 0; i < kSpecies; ++i)
    if (kSpeciesNames[i] == name) return i;
  r.fail(key, "must be one of a, c, s, in, got \"" + name + "\"");
}

// One number per species from an object {"a": .., "c": .., "s": .., "in": ..}.
std::array<double, kSpecies> per_species(const Reader& block, double fallback, bool positive) {
  std::array<double, kSpecies> out{};
  for (int i = 0; i < kSpecies; ++i) {
    const std::string key(kSpeciesNames[i]);
    out[i] = positive ? block.positive(key, fallback) : block.non_negative(key, fallback);
  }
  block.finish();
  return out;
}

void check_initial_file(const Reader& r, const std::string& key, const std::string& path) {
  try {
    auto file = h5::open_file(path, h5::Mode::read);
    for (auto name : {"phi", "a", "c", "s", "in"}) {
      const auto d = h5::dims(file.get(), "/snapshots/" + std::string(name));
      if (d.size() != 3 || d[0] == 0 || d[1] != d[2])
        r.fail(key, "'" + path + "' holds no square snapshot of " + std::string(name));
    }
    auto grid = h5::open_group(file.get(), "/grid");
    h5::read_attr_double(grid.get(), "L");  // a different grid is resampled on load
  } catch (const h5::Error& e) {
    r.fail(key, "cannot read '" + path + "' (" + e.what() + ")");
  }
}

void load_initial(const Reader& r, Scene& s, const std::string& base_dir) {
  InitialState& init = s.initial;
  const bool uniform = r.has("levels"), file = r.has("file"), profile = r.has("profile");
  if (int(uniform) + int(file) + int(profile) != 1)
    r.fail("levels", "exactly one of levels, file, profile must be given");
  // Levels or a stored pattern, either one perturbed by seed (a mirror-symmetric profile never
  // breaks its symmetry in a deterministic engine unless something does).
  if (auto p = r.optional_object("perturbation")) {
    init.perturbation.species = species_index(*p, "species", p->string("species", "a"));
    init.perturbation.mode = p->integer("mode", 0, 64, 1);
    init.perturbation.amplitude = p->in_range("amplitude", 0, 1, 0);
    init.perturbation.angle = p->number("angle", 0);
    init.perturbation.noise = p->in_range("noise", 0, 1, 0);
    p->finish();
  }
  if (uniform) {
    init.kind = InitialState::Kind::uniform;
    init.level = per_species(r.object("levels"), 0.0, false);
  } else {
    init.kind = InitialState::Kind::file;
    if (file) {
      const fs::path path = r.string("file");
      init.file = path.is_absolute() ? path.string() : (fs::path(base_dir) / path).string();
      init.file = fs::absolute(init.file).lexically_normal().string();
      r.set_resolved("file", init.file);  // so that a resumed run finds it from anywhere
      check_initial_file(r, "file", init.file);
    } else {
      const std::string name = r.string("profile");
      init.file = (fs::path(profiles_dir()) / (name + ".h5")).string();
      if (!fs::exists(init.file))
        r.fail("profile", "no profile named \"" + name + "\" in " + profiles_dir() +
                              " (make it with: amoeba profiles make)");
      check_initial_file(r, "profile", init.file);
    }
    init.use_phi = r.boolean("use_phi", false);
  }
  if (auto sc = r.optional_object("scale")) init.scale = per_species(*sc, 1.0, true);
  r.finish();
}

// A cadence that can never finish (series_interval 1e-9 s over 1000 s) is refused at load time,
// before anything is written. Bounds documented in schemas/scene.schema.json and the README.
constexpr double kMaxSeriesRows = 1e6, kMaxSnapshots = 1e4, kMaxCheckpoints = 1e5;

void check_count(const Reader& r, const std::string& key, double interval, double end,
                 double limit, const char* what) {
  const double count = end / interval;
  if (!(count <= limit)) {
    char rule[200];
    std::snprintf(rule, sizeof rule, "%g s over time.end = %g s gives %.3g %s; at most %g allowed",
                  interval, end, count, what, limit);
    r.fail(key, rule);
  }
}

}  // namespace

std::string profiles_dir() {
  if (const char* env = std::getenv("AMOEBA_PROFILES"); env && *env) return env;
  return (fs::path(kSourceDir) / "results" / "profiles").string();
}

Scene load_scene(const nlohmann::json& given, const std::string& base_dir) {
  Scene s;
  const nlohmann::json json = apply_preset(given);
  nlohmann::json resolved = nlohmann::json::object();
  Reader root(json, "scene", &resolved);
  // Recorded next to the settings it chose.
  if (root.has("preset")) root.choice("preset", preset_names(), "");

  {
    Reader d = root.object("domain");
    const double L = d.positive("L");
    const int N = d.integer("N", 1, 4096);
    if (N % 2) d.fail("N", "must be even (FFT sizes), got " + std::to_string(N));
    d.finish();
    s.grid = Grid(N, L);
  }
  s.eps = root.positive("eps");
  if (s.eps < 2 * s.grid.h)
    root.fail("eps", "must be >= 2 h = " + std::to_string(2 * s.grid.h) +
                         " (the interface needs at least two cells), got " +
                         std::to_string(s.eps));
  {
    Reader c = root.object("cell");
    s.cell.R0 = c.positive("R0");
    if (c.has("center")) {
      const auto ctr = c.numbers("center", 2);
      s.cell.center = {ctr[0], ctr[1]};
    } else {
      s.cell.center = {0.5 * s.grid.L, 0.5 * s.grid.L};
      resolved["cell"]["center"] = {s.cell.center[0], s.cell.center[1]};
    }
    if (c.has("modes")) {
      const auto& modes = c.raw("modes");
      if (!modes.is_array()) c.fail("modes", "must be an array of {m, amplitude, phase}");
      for (std::size_t k = 0; k < modes.size(); ++k) {
        Reader m(modes[k], c.child_path("modes") + "[" + std::to_string(k) + "]");
        s.cell.modes.push_back(
            {m.integer("m", 1, 64), m.in_range("amplitude", -0.5, 0.5, 0), m.number("phase", 0)});
        m.finish();
      }
    }
    c.finish();
    if (s.cell.R0 + s.eps >= 0.5 * s.grid.L)
      root.fail("cell", "R0 + eps must be < L/2 (the cell must fit the box)");
  }
  {
    Reader sp = root.object("species");
    for (int i = 0; i < kSpecies; ++i) {
      Reader one = sp.object(std::string(kSpeciesNames[i]));
      s.D[i] = one.positive("D");
      one.finish();
    }
    sp.finish();
  }
  load_initial(root.object("initial"), s, base_dir);
  {
    Reader r = root.object("reactions");
    s.reactions = {r.non_negative("k1", 0), r.non_negative("k11", 0), r.non_negative("k12", 0),
                   r.non_negative("k2", 0), r.non_negative("k3", 0), r.positive("a_max")};
    r.finish();
  }
  {
    static const nlohmann::json empty = nlohmann::json::object();
    Reader m = root.has("mechanics") ? root.object("mechanics")
                                     : Reader(empty, "scene.mechanics", &resolved["mechanics"]);
    Mechanics& k = s.mechanics;
    k.sigma0 = m.non_negative("sigma0", k.sigma0);
    k.k_sigma = m.number("k_sigma", k.k_sigma);
    k.kC = m.number("kC", k.kC);
    k.alpha = m.non_negative("alpha", k.alpha);
    k.A0 = m.non_negative("A0", k.A0);
    k.beta = m.non_negative("beta", k.beta);
    k.nu = m.positive("nu", k.nu);
    k.rho = m.positive("rho", k.rho);
    m.finish();
  }
  {
    const auto& effects = root.raw("effects");
    if (!effects.is_object()) root.fail("effects", "must be an object {name: {options}}");
    s.effects = effects;  // each effect validates its own block when it is built
  }
  {
    Reader t = root.object("time");
    s.time.end = t.positive("end");
    const std::string integrator =
        t.choice("integrator", {"forward_euler", "imex"}, "forward_euler");
    s.time.integrator = integrator == "imex" ? TimePolicy::Integrator::imex
                                               : TimePolicy::Integrator::forward_euler;
    if (t.has("dt")) s.time.dt = t.positive("dt");
    s.time.safety = t.in_range("safety", 1e-3, 1.0, s.time.safety);
    s.time.tolerance = t.in_range("tolerance", 1e-8, 0.5, s.time.tolerance);
    s.time.dt_max = t.positive("dt_max", s.time.dt_max);
    s.time.dt_min = t.in_range("dt_min", 1e-12, 1.0, s.time.dt_min);
    if (s.time.dt) check_count(t, "dt", *s.time.dt, s.time.end, kMaxSteps, "steps");
    if (s.time.dt && *s.time.dt < s.time.dt_min)
      t.fail("dt", "must be >= dt_min = " + std::to_string(s.time.dt_min) +
                       " s (a run at a smaller step cannot finish)");
    t.finish();
  }
  {
    Reader o = root.object("output");
    s.output.snapshot_interval = o.positive("snapshot_interval");
    s.output.series_interval = o.positive("series_interval", s.output.snapshot_interval / 10);
    s.output.checkpoint_interval =
        o.positive("checkpoint_interval", 10 * s.output.snapshot_interval);
    const double end = s.time.end;
    check_count(o, "snapshot_interval", s.output.snapshot_interval, end, kMaxSnapshots,
                "snapshots");
    check_count(o, "series_interval", s.output.series_interval, end, kMaxSeriesRows,
                "time-series rows");
    check_count(o, "checkpoint_interval", s.output.checkpoint_interval, end, kMaxCheckpoints,
                "checkpoints");
    o.finish();
  }
  s.seed = static_cast<std::uint64_t>(root.integer("seed", 0, 2147483647, 1));
  root.finish();
  s.resolved = std::move(resolved);
  return s;
}

Scene load_scene_file(const std::string& path) {
  nlohmann::json json;
  try {
    json = parse_json_file(path);
  } catch (const JsonError& e) {
    throw InputError(path + ": " + e.what());
  }
  return load_scene(json, fs::path(path).parent_path().string());
}

}  // namespace amoeba
