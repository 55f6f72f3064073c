#pragma once
// The sweep file's options, declared once (scene/options.hpp, as every scene section and
// effect is): types, ranges, defaults and one line of doc. The plan reads the file through this
// declaration (plan.cpp), and `amoeba schema --sweep` prints the JSON Schema made from it
// (schemas/sweep.schema.json is that output). Structured values that the plan's own code reads
// (base, set, axes, cases) carry the schema of their value beside their declaration.
#include <memory>

#include <nlohmann/json.hpp>

#include "analysis/run_length.hpp"
#include "scene/options.hpp"
#include "scene/reader.hpp"

namespace amoeba::sweep {

std::shared_ptr<const Block> sweep_options();
nlohmann::json sweep_schema();

// A `run_length` object read through its declaration (the sweep file's, repeated in a task
// file).
analysis::RunLengthPolicy read_run_length(const Reader& r);

}  // namespace amoeba::sweep
