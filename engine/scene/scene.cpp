#include "scene/scene.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "input/json_parse.hpp"
#include "io/h5.hpp"
#include "io/snapshot.hpp"
#include "scene/data_dirs.hpp"
#include "scene/preset.hpp"
#include "scene/reader.hpp"
#include "scene/scene_schema.hpp"

namespace amoeba {
namespace {

namespace fs = std::filesystem;

int species_index(const Reader& r, const std::string& key, const std::string& name) {
  for (int i = 0; i < kSpecies; ++i)
    if (kSpeciesNames[i] == name) return i;
  r.fail(key, "must be one of a, c, s, in, got \"" + name + "\"");
}

// One number per species from an object {"a": .., "c": .., "s": .., "in": ..}.
std::array<double, kSpecies> per_species(const Reader& block) {
  std::array<double, kSpecies> out{};
  for (int i = 0; i < kSpecies; ++i) out[i] = block.read_number(std::string(kSpeciesNames[i]));
  block.finish();
  return out;
}

void check_initial_file(const Reader& r, const std::string& key, const std::string& path) {
  try {
    auto file = h5::open_file(path, h5::Mode::read);
    if (const std::string missing = start_fields_missing(file.get()); !missing.empty())
      r.fail(key, "'" + path + "' " + missing);
    for (const auto& name : start_field_names()) {
      const auto d = h5::dims(file.get(), "/snapshots/" + name);
      if (d.size() != 3 || d[0] == 0 || d[1] != d[2])
        r.fail(key, "'" + path + "' holds no square snapshot of " + name);
    }
    for (auto name : {"t", "origin"}) h5::dims(file.get(), "/snapshots/" + std::string(name));
    auto grid = h5::open_group(file.get(), "/grid");
    h5::read_attr_double(grid.get(), "L");  // a different grid is resampled on load
  } catch (const h5::Error& e) {
    r.fail(key, "cannot read '" + path + "' (" + e.what() + ")");
  }
}

void load_initial(const Reader& r, Scene& s, const std::string& base_dir) {
  InitialState& init = s.initial;
  // Exactly one of them (declared, checked by the reader).
  const bool uniform = r.has("levels"), file = r.has("file");
  // Levels or a stored pattern, either one perturbed by seed (a mirror-symmetric profile never
  // breaks its symmetry in a deterministic engine unless something does).
  if (auto p = r.optional_object("perturbation")) {
    init.perturbation.species = species_index(*p, "species", p->read_choice("species"));
    init.perturbation.mode = p->read_integer("mode");
    init.perturbation.amplitude = p->read_number("amplitude");
    init.perturbation.angle = p->read_number("angle");
    init.perturbation.noise = p->read_number("noise");
    p->finish();
  }
  if (uniform) {
    init.kind = InitialState::Kind::uniform;
    init.level = per_species(r.object("levels"));
  } else {
    init.kind = InitialState::Kind::file;
    if (file) {
      const fs::path path = r.read_string("file");
      init.file = path.is_absolute() ? path.string() : (fs::path(base_dir) / path).string();
      init.file = fs::absolute(init.file).lexically_normal().string();
      r.set_resolved("file", init.file);  // so that a resumed run finds it from anywhere
      check_initial_file(r, "file", init.file);
    } else {
      const std::string name = r.read_string("profile");
      init.file = (fs::path(profiles_dir()) / (name + ".h5")).string();
      if (!fs::exists(init.file))
        r.fail("profile", "no profile named \"" + name + "\" in " + profiles_dir() +
                              " (make it with: amoeba profiles make)");
      check_initial_file(r, "profile", init.file);
    }
    init.use_phi = r.read_boolean("use_phi");
  }
  if (auto sc = r.optional_object("scale")) init.scale = per_species(*sc);
  r.finish();
}

// A cadence that can never finish (series_interval 1e-9 s over 1000 s) is refused at load time,
// before anything is written. Bounds documented in schemas/scene.schema.json and the README.
constexpr double kMaxSeriesRows = 1e6, kMaxSnapshots = 1e4, kMaxCheckpoints = 1e5;

void check_count(const Reader& r, const std::string& key, double interval, double end, double limit,
                 const char* what) {
  const double count = end / interval;
  if (!(count <= limit)) {
    char rule[200];
    std::snprintf(rule, sizeof rule, "%g s over time.end = %g s gives %.3g %s; at most %g allowed",
                  interval, end, count, what, limit);
    r.fail(key, rule);
  }
}

}  // namespace

Scene load_scene(const nlohmann::json& given, const std::string& base_dir) {
  Scene s;
  const nlohmann::json json = apply_preset(given);
  nlohmann::json resolved = nlohmann::json::object();
  const auto declaration = scene_options();
  Reader root(json, "scene", &resolved, declaration.get());
  // Recorded next to the settings it chose.
  if (root.has("preset")) root.read_choice("preset");

  {
    Reader d = root.object("domain");
    const double L = d.read_number("L");
    const int N = d.read_integer("N");
    d.finish();
    s.grid = Grid(N, L);
  }
  s.eps = root.read_number("eps");
  if (s.eps < 2 * s.grid.h)
    root.fail("eps", "must be >= 2 h = " + std::to_string(2 * s.grid.h) +
                         " (the interface needs at least two cells), got " + std::to_string(s.eps));
  {
    Reader c = root.object("cell");
    s.cell.R0 = c.read_number("R0");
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
      const Block* mode_declaration = declaration->at("cell").block->at("modes").block.get();
      for (std::size_t k = 0; k < modes.size(); ++k) {
        Reader m(modes[k], c.child_path("modes") + "[" + std::to_string(k) + "]", nullptr,
                 mode_declaration);
        const int wave_number = m.read_integer("m");
        const double amplitude = m.read_number("amplitude");
        s.cell.modes.push_back({wave_number, amplitude, m.read_number("phase")});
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
      s.D[i] = one.read_number("D");
      one.finish();
    }
    sp.finish();
  }
  load_initial(root.object("initial"), s, base_dir);
  {
    Reader r = root.object("reactions");
    s.reactions = {r.read_number("k1"), r.read_number("k11"), r.read_number("k12"),
                   r.read_number("k2"), r.read_number("k3"),  r.read_number("a_max")};
    r.finish();
  }
  {
    static const nlohmann::json empty = nlohmann::json::object();
    Reader m = root.has("mechanics") ? root.object("mechanics")
                                     : Reader(empty, "scene.mechanics", &resolved["mechanics"],
                                              declaration->at("mechanics").block.get());
    using M = Mechanics;
    read_numbers(m, s.mechanics,
                 {{"sigma0", &M::sigma0},
                  {"k_sigma", &M::k_sigma},
                  {"kC", &M::kC},
                  {"alpha", &M::alpha},
                  {"A0", &M::A0},
                  {"beta", &M::beta},
                  {"nu", &M::nu},
                  {"rho", &M::rho}});
    m.finish();
  }
  {
    const auto& effects = root.raw("effects");
    if (!effects.is_object()) root.fail("effects", "must be an object {name: {options}}");
    s.effects = effects;  // each effect validates its own block when it is built
  }
  {
    Reader t = root.object("time");
    s.time.end = t.read_number("end");
    const std::string integrator = t.read_choice("integrator");
    s.time.integrator =
        integrator == "imex" ? TimePolicy::Integrator::imex : TimePolicy::Integrator::forward_euler;
    if (t.has("dt")) s.time.dt = t.read_number("dt");
    s.time.safety = t.read_number("safety");
    s.time.tolerance = t.read_number("tolerance");
    s.time.dt_max = t.read_number("dt_max");
    s.time.dt_min = t.read_number("dt_min");
    if (s.time.dt) check_count(t, "dt", *s.time.dt, s.time.end, kMaxSteps, "steps");
    if (s.time.dt && *s.time.dt < s.time.dt_min)
      t.fail("dt", "must be >= dt_min = " + std::to_string(s.time.dt_min) +
                       " s (a run at a smaller step cannot finish)");
    t.finish();
  }
  {
    Reader o = root.object("output");
    s.output.snapshot_interval = o.read_number("snapshot_interval");
    s.output.series_interval = o.read_number("series_interval", s.output.snapshot_interval / 10);
    s.output.checkpoint_interval =
        o.read_number("checkpoint_interval", 10 * s.output.snapshot_interval);
    const double end = s.time.end;
    check_count(o, "snapshot_interval", s.output.snapshot_interval, end, kMaxSnapshots,
                "snapshots");
    check_count(o, "series_interval", s.output.series_interval, end, kMaxSeriesRows,
                "time-series rows");
    check_count(o, "checkpoint_interval", s.output.checkpoint_interval, end, kMaxCheckpoints,
                "checkpoints");
    s.output.snapshots.fields = o.read_subset("fields");
    s.output.snapshots.float32 = o.read_choice("precision") == "float32";
    if (o.has("digits")) s.output.snapshots.digits = o.read_integer("digits");
    o.finish();
  }
  s.seed = static_cast<std::uint64_t>(root.read_integer("seed"));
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
