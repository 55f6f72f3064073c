#include "scene/scene_schema.hpp"

#include <string>
#include <vector>

#include "core/species.hpp"
#include "effects/effect.hpp"
#include "io/snapshot_layout.hpp"
#include "scene/preset.hpp"

namespace amoeba {
namespace {

using BlockPtr = std::shared_ptr<const Block>;

// One number per species, {"a": .., "c": .., "s": .., "in": ..}.
BlockPtr per_species(const std::string& doc, const std::string& unit, bool positive,
                     double fallback) {
  auto b = std::make_shared<Block>(doc);
  for (const auto name : kSpeciesNames) {
    auto d = b->number(std::string(name), "species " + std::string(name)).fallback(fallback);
    if (!unit.empty()) d.unit(unit);
    positive ? d.positive() : d.non_negative();
  }
  return b;
}

BlockPtr domain() {
  auto b = std::make_shared<Block>("the periodic box");
  b->number("L", "side of the periodic box").unit("um").positive().required();
  b->integer("N",
             "cells per side, even; at most 4096, a memory bound (tens of N x N fields); "
             "required unless the scene names a preset, which sets it from eps / h")
      .range(1, 4096)
      .multiple_of(2);
  return b;
}

BlockPtr cell() {
  auto mode = std::make_shared<Block>("one Fourier mode of the initial radius");
  mode->integer("m", "angular wave number").range(1, 64).required();
  mode->number("amplitude", "relative to R0").range(-0.5, 0.5).fallback(0.0);
  mode->number("phase", "angle of its maximum").unit("rad").fallback(0.0);
  auto b = std::make_shared<Block>("the initial cell; R0 + eps must be < L/2");
  b->number("R0", "radius of the initial circle").unit("um").positive().required();
  b->numbers("center", 2, "centre of the cell; default the box centre").unit("um");
  b->list("modes", mode, "r0(theta) = R0 (1 + sum amplitude cos(m (theta - phase)))");
  return b;
}

BlockPtr species() {
  auto one = std::make_shared<Block>("one species");
  one->number("D", "diffusion constant").unit("um^2/s").positive().required();
  auto b = std::make_shared<Block>(
      "activator a, complex c (cortex), substrate s, inhibitor in (cytosol)");
  for (const auto name : kSpeciesNames)
    b->object(std::string(name), one, "species " + std::string(name)).required();
  return b;
}

BlockPtr initial() {
  auto p = std::make_shared<Block>("a seeded perturbation of one species");
  p->choice("species", {"a", "c", "s", "in"}, "the species perturbed").fallback("a");
  p->integer("mode", "angular mode of cos(mode (theta - angle))").range(0, 64).fallback(1);
  p->number("amplitude", "relative amplitude of the mode").range(0, 1).fallback(0.0);
  p->number("angle", "angle of the mode's maximum").unit("rad").fallback(0.0);
  p->number("noise", "relative uniform noise per cell, seeded").range(0, 1).fallback(0.0);
  auto b = std::make_shared<Block>(
      "exactly one of levels (C = level * confinement weight), file (last snapshot of a run "
      "file), profile (a named stored profile)");
  b->object("levels", per_species("uniform levels", "", false, 0.0), "uniform levels");
  b->object("perturbation", p,
            "multiplies one species by 1 + amplitude cos(mode (theta - angle)) + noise u, u "
            "uniform in [-1, 1] from the seed; on a file or profile start the species total is "
            "then restored exactly (the seeded symmetry breaking of a stored pattern)");
  b->string("file", "a run file whose last snapshot supplies the species (relative to the scene)");
  b->string("profile", "a stored profile by name (amoeba profiles make)");
  b->boolean("use_phi", "with file or profile: take phi from it too").fallback(false);
  b->object("scale",
            per_species("multiplies each species on load (protein totals as a sweep axis)", "",
                        true, 1.0),
            "multiplies each species on load");
  b->one_of({"levels", "file", "profile"});
  return b;
}

BlockPtr reactions() {
  auto b =
      std::make_shared<Block>("G = s (1 - a/a_max)(k1 w_m + k11 a + k12 c), F = k2 a in, B = k3 c");
  b->number("k1", "basal activation, times the cortex weight")
      .unit("1/s")
      .non_negative()
      .fallback(0.0);
  b->number("k11", "autocatalytic activation by a").unit("1/(conc s)").non_negative().fallback(0.0);
  b->number("k12", "activation by the complex c").unit("1/(conc s)").non_negative().fallback(0.0);
  b->number("k2", "binding of activator and inhibitor")
      .unit("1/(conc s)")
      .non_negative()
      .fallback(0.0);
  b->number("k3", "decay of the complex").unit("1/s").non_negative().fallback(0.0);
  b->number("a_max", "activator saturation").unit("conc").positive().required();
  return b;
}

BlockPtr mechanics() {
  auto b = std::make_shared<Block>("cortical forces and the fluid; forces per unit density");
  b->number("sigma0", "base cortical tension").non_negative().fallback(1.0);
  b->number("k_sigma", "tension coupling: sigma = sigma0 + k_sigma a").fallback(0.0);
  b->number("kC", "protrusion coupling: kC a n delta").fallback(0.0);
  b->number("alpha", "area constraint: -alpha (A - A0) n delta").non_negative().fallback(0.05);
  b->number("A0", "target area; 0 means the initial area")
      .unit("um^2")
      .non_negative()
      .fallback(0.0);
  b->number("beta", "drag coefficient: -beta v").unit("1/s").non_negative().fallback(0.05);
  b->number("nu", "kinematic viscosity").unit("um^2/s").positive().fallback(1.0);
  b->number("rho", "density (pressure scale)").positive().fallback(1.0);
  return b;
}

BlockPtr effects() {
  auto b = std::make_shared<Block>(
      "effect name -> its numerical options; only the effects named here are simulated");
  for (const EffectEntry& e : effect_registry()) b->object(e.name, e.options(), e.options()->doc());
  return b;
}

BlockPtr time() {
  auto b = std::make_shared<Block>("time integration");
  b->number("end", "simulated time to reach").unit("s").positive().required();
  b->choice("integrator", {"forward_euler", "imex"},
            "forward_euler: the paper's scheme, every term explicit; imex: the stiff reaction "
            "losses implicit with the cytosolic diffusion, dt from an error estimate")
      .fallback("forward_euler");
  b->number("dt",
            "fixed step; refused above the stability limit or beyond 1e8 steps; default: "
            "safety x limit (and, for imex, the error controller)")
      .unit("s")
      .positive();
  b->number("safety", "fraction of the smallest stability limit").range(1e-3, 1.0).fallback(0.8);
  b->number("tolerance", "imex: relative local error per step that sets dt")
      .range(1e-8, 0.5)
      .fallback(1e-3);
  b->number("dt_max", "imex: largest step the error controller may take")
      .unit("s")
      .positive()
      .fallback(0.5);
  b->number("dt_min",
            "a step the policy wants below this stops the run (exit 3); a scene whose "
            "stability limit is already below it is refused")
      .unit("s")
      .range(1e-12, 1.0)
      .fallback(1e-8);
  return b;
}

BlockPtr output() {
  auto b = std::make_shared<Block>(
      "refused at load time when time.end / interval exceeds 1e4 snapshots, 1e6 time-series rows "
      "or 1e5 checkpoints (a run that could never finish)");
  b->number("snapshot_interval", "time between snapshots").unit("s").positive().required();
  b->number("series_interval", "time between time-series rows; default snapshot_interval / 10")
      .unit("s")
      .positive();
  b->number("checkpoint_interval", "time between checkpoints; default 10 x snapshot_interval")
      .unit("s")
      .positive();
  b->subset("fields", snapshot_field_names(),
            "snapshot fields run.h5 keeps, each once; phi always (every reader needs the cell); "
            "vx, vy, p exist only with flow; a start from the file (initial.file) needs phi and "
            "all four species; the analysis reads phi, a, vx, vy")
      .fallback(snapshot_field_names())
      .must_hold("phi");
  b->choice("precision", {"float64", "float32"},
            "storage of the snapshot fields (the time series and checkpoints stay float64)")
      .fallback("float64");
  b->integer("digits",
             "lossy: snapshot fields kept to this many decimal places (absolute error "
             "below one unit of the last; HDF5 scale-offset); default exact at "
             "`precision`")
      .range(0, 12);
  return b;
}

}  // namespace

std::shared_ptr<const Block> scene_options() {
  static const BlockPtr root = [] {
    auto b = std::make_shared<Block>(
        "One run of the model: domain, cell, species, reactions, mechanics, the effects to "
        "simulate, time and output. Units: micrometres, seconds. The engine's loader enforces "
        "the same rules and names the key and the rule on error.");
    b->choice("preset", preset_names(),
              "accuracy preset: fills domain.N (from eps / h), time.integrator, time.tolerance, "
              "effects.diffusion.scheme and effects.reinit.every where the scene leaves them "
              "out; explicit settings win (table in README, measured in "
              "results/accuracy-cost.md)");
    b->object("domain", domain(), "the periodic box").required();
    b->number("eps", "interface width of the tanh profile; must be >= 2 h")
        .unit("um")
        .positive()
        .required();
    b->object("cell", cell(), "the initial cell").required();
    b->object("species", species(), "diffusion constants of the four species").required();
    b->object("initial", initial(), "the initial species (and phi)").required();
    b->object("reactions", reactions(), "the reaction rates").required();
    b->object("mechanics", mechanics(), "the physical parameters of the forces and the fluid");
    b->object("effects", effects(), "the effects to simulate").required();
    b->object("time", time(), "time integration").required();
    b->object("output", output(), "output cadence and what run.h5 keeps").required();
    b->integer("seed", "seed of the initial noise").range(0, 2147483647).fallback(1);
    return BlockPtr(b);
  }();
  return root;
}

nlohmann::json scene_schema() {
  nlohmann::json s = scene_options()->schema();
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["$id"] = "https://amoeba.invalid/schemas/scene.schema.json";
  s["title"] = "amoeba scene";
  // Without a preset the grid size must be given.
  s["if"] = {{"not", {{"required", {"preset"}}}}};
  s["then"] = {{"properties", {{"domain", {{"required", {"N"}}}}}}};
  return s;
}

std::string effects_table() {
  std::string out = "| effect | what it adds | options |\n|---|---|---|\n";
  for (const EffectEntry& e : effect_registry()) {
    const auto block = e.options();
    std::string options;
    for (const Option& o : block->options()) {
      options += (options.empty() ? "`" : ", `") + o.key + "`";
      if (!o.fallback.is_null()) options += " (" + o.fallback.dump() + ")";
    }
    out +=
        "| `" + e.name + "` | " + block->doc() + " | " + (options.empty() ? "-" : options) + " |\n";
  }
  return out;
}

}  // namespace amoeba
