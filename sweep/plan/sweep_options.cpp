#include "sweep/plan/sweep_options.hpp"

#include "scene/preset_table.hpp"
#include "sweep/plan/plan.hpp"

namespace amoeba::sweep {
namespace {

using BlockPtr = std::shared_ptr<const Block>;
using nlohmann::json;

// Keys of a sweep that name scene keys: JSON pointers.
const json kPointerKeys = {{"pattern", "^/"}};

json axis_schema() {
  const json range = {
      {"description",
       "[start, stop, count]: count evenly spaced values from start to stop inclusive (count 1: "
       "start only), rounded to 12 significant digits; integer endpoints with an integer step "
       "give integers."},
      {"type", "array"},
      {"prefixItems",
       {{{"type", "number"}},
        {{"type", "number"}},
        {{"type", "integer"}, {"minimum", 1}, {"maximum", kMaxAxisValues}}}},
      {"minItems", 3},
      {"maxItems", 3}};
  return {{"oneOf",
           {{{"type", "array"},
             {"minItems", 1},
             {"maxItems", kMaxAxisValues},
             {"uniqueItems", true},
             {"description", "Explicit values."}},
            {{"type", "object"},
             {"additionalProperties", false},
             {"required", {"range"}},
             {"properties", {{"range", range}}}}}}};
}

json axes_schema() {
  const json replicates = {
      {"oneOf",
       {{{"type", "integer"}, {"minimum", 1}, {"maximum", kMaxAxisValues}},
        {{"type", "array"},
         {"minItems", 1},
         {"uniqueItems", true},
         {"items", {{"type", "integer"}, {"minimum", 0}, {"maximum", 2147483647}}}}}}};
  return {{"type", "object"},
          {"propertyNames", {{"pattern", "^(kC|k_sigma|profile|preset|replicates|/.*)$"}}},
          {"properties", {{"replicates", replicates}}},
          {"additionalProperties", axis_schema()}};
}

BlockPtr limits() {
  const Limits defaults;
  auto b = std::make_shared<Block>("what one point may cost and how often it is tried");
  b->number("timeout_s",
            "wall seconds per attempt of one point; then it is killed and counts as failed")
      .unit("s")
      .range(0, kMaxTimeout)
      .positive()
      .fallback(defaults.timeout_s);
  b->integer("max_retries",
             "extra attempts after a crash, timeout or instability; a scene the engine rejects "
             "(exit 2) and a model stop (negative tension) are not retried; a numerical "
             "instability at a preset is first re-run at the next finer preset, whatever this "
             "limit says")
      .range(0, 100)
      .fallback(defaults.max_retries);
  b->integer("memory_mb",
             "address space each engine process may take (RLIMIT_AS; none if absent); a point "
             "whose run needs more fails as out_of_memory (engine exit 6) and is not retried")
      .unit("MB")
      .range(64, 1 << 20);
  return b;
}

BlockPtr run_length() {
  const analysis::RunLengthPolicy defaults;
  auto b = std::make_shared<Block>(
      "Early stop and extension. Present (even {}): each run goes in pieces of check_interval "
      "seconds (`amoeba run --until`), is classified after each piece, and stops once its class "
      "has settled: the same class and RD pattern at every look over `periods` characteristic "
      "times (the RD period of a rotation or oscillation, else persistence_time), each look with "
      "margin >= min_margin, and the margin now not below (1 - max_margin_drop) of its best in "
      "that span. A run still undetermined at time.end continues to extend_to. The row records "
      "ended_by (end, settled, extended, cap) and t_reached. Needs /time/end in every point's "
      "scene.");
  b->number("check_interval",
            "simulated time between looks: a multiple of /output/snapshot_interval, and at least "
            "7 of them (the classifier needs 8 snapshots)")
      .unit("s")
      .range(0, 1e7)
      .positive()
      .fallback(defaults.check_interval);
  b->number("periods",
            "characteristic times (RD periods, or persistence times) the class must have held")
      .range(1, 1e4)
      .fallback(defaults.periods);
  b->number("persistence_time",
            "the characteristic time of a static patch (no periodic RD pattern); a straight "
            "run's own persistence time cannot be measured before it turns")
      .unit("s")
      .range(0, 1e7)
      .positive()
      .fallback(defaults.persistence_time);
  b->number("min_margin", "every look in the span at least this far inside its rule")
      .range(0, 1e3)
      .fallback(defaults.min_margin);
  b->number("max_margin_drop",
            "fraction of its best margin in the span the margin may have lost (more: a runner "
            "that began to turn, a stationary cell whose trajectory nears its edge)")
      .range(0, 1)
      .fallback(defaults.max_margin_drop);
  b->number("extend_to",
            "a run undetermined at time.end continues until a look finds a class, at most to "
            "this time; 0 (or <= time.end): never extended")
      .unit("s")
      .range(0, 1e7)
      .fallback(defaults.extend_to);
  return b;
}

}  // namespace

std::shared_ptr<const Block> sweep_options() {
  static const BlockPtr root = [] {
    auto b = std::make_shared<Block>(
        "A base scene plus axes; the Cartesian product of the axes is the set of points. Each "
        "point is the base scene with `set` and its axis values written in, named by the "
        "FNV-1a 64 hash of that scene's canonical JSON (sorted keys). `amoeba sweep` enforces "
        "these rules itself and names the key path of the first violation (exit 2).");
    b->string("name", "label; defaults to the file's stem").non_empty();
    b->string("description", "free text");
    b->any("base",
           "the base scene: an inline scene object, or the path of a scene file relative to the "
           "sweep file (not a sweep file). Before anything is written, every point (base, `set` "
           "and its axis values) is validated by the engine's own scene loader in-process, every "
           "`set` and axis pointer must name a key of the scene schema, and each run must hold "
           "the snapshots the classifier needs; any failure is exit 2 naming the sweep key, the "
           "point and the rule")
        .value_schema({{"oneOf", {{{"type", "object"}}, {{"type", "string"}, {"minLength", 1}}}}})
        .required();
    b->choice("preset", preset_names(),
              "accuracy preset of every point (the scene's /preset); explicit scene settings, "
              "`set` and axes still win (the scene schema and README)");
    b->any("set",
           "scene keys fixed for every point, by JSON pointer (e.g. {\"/time/end\": 50}); null "
           "removes the key (e.g. /initial/levels when the axes set /initial/profile, which the "
           "engine takes as an alternative to it)")
        .value_schema({{"type", "object"}, {"propertyNames", kPointerKeys}});
    b->any("axes",
           "kC -> /mechanics/kC, k_sigma -> /mechanics/k_sigma, profile -> /initial/profile, "
           "preset -> /preset, replicates -> /seed (a count N for seeds 1..N, or a list of "
           "seeds; refused unless the initial perturbation has noise); any other scene key by "
           "its JSON pointer (into an array: an existing index only). Two names for one key are "
           "an error. At most 1e4 values per axis and 1e5 points in all")
        .value_schema(axes_schema())
        .required();
    b->any("cases",
           "parameter sets to cross with the axes, for a search over sets that are not a "
           "Cartesian product (e.g. one parameter changed at a time): each case is {JSON "
           "pointer: value}, written into the scene after `set` and before the axes; {} is the "
           "base set. Every point of a case is enumerated before the next case's. A case may "
           "not name an axis' key, may not hold null (`set` removes keys), and two cases may "
           "not be the same set. A case's keys are recorded with the point's axes "
           "(points.axes_json), so `amoeba claims --per-set` scores each set on its own and "
           "refinement refines each set on its own. At most 1000 cases; cases times axes at "
           "most 1e5 points")
        .value_schema({{"type", "array"},
                       {"minItems", 1},
                       {"maxItems", kMaxCases},
                       {"items", {{"type", "object"}, {"propertyNames", kPointerKeys}}}});
    b->object("limits", limits(), "what one point may cost");
    b->object("run_length", run_length(), "early stop and extension");
    return BlockPtr(b);
  }();
  return root;
}

nlohmann::json sweep_schema() {
  json s = sweep_options()->schema();
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["$id"] = "https://amoeba.invalid/schemas/sweep.schema.json";
  s["title"] = "amoeba sweep file";
  return s;
}

analysis::RunLengthPolicy read_run_length(const Reader& r) {
  using P = analysis::RunLengthPolicy;
  P p;
  read_numbers(r, p,
               {{"check_interval", &P::check_interval},
                {"periods", &P::periods},
                {"persistence_time", &P::persistence_time},
                {"min_margin", &P::min_margin},
                {"max_margin_drop", &P::max_margin_drop},
                {"extend_to", &P::extend_to}});
  r.finish();
  return p;
}

}  // namespace amoeba::sweep
