// `amoeba schema`: the JSON Schema of a scene, generated from the declarations of every scene
// section and effect (scene/scene_schema.hpp), or of a sweep file (sweep/plan/sweep_options.hpp).
// schemas/scene.schema.json and schemas/sweep.schema.json are its output.
#include <cstdio>
#include <string>

#include "cli/command.hpp"
#include "cli/command_line.hpp"
#include "scene/scene_schema.hpp"
#include "sweep/plan/sweep_options.hpp"

namespace amoeba {
namespace {

int cmd_schema(int argc, char** argv) {
  bool table = false, sweep_file = false;
  CLI::App app(
      "amoeba schema [--effects-table | --sweep]\n\n"
      "Prints the JSON Schema of a scene (schemas/scene.schema.json is this output), made from "
      "the\noptions each scene section and each effect declares; with --sweep, that of a sweep "
      "file\n(schemas/sweep.schema.json).",
      "amoeba schema");
  auto* effects = app.add_flag("--effects-table", table, "print README's effect table (Markdown)");
  app.add_flag("--sweep", sweep_file, "print the JSON Schema of a sweep file")->excludes(effects);
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  const std::string text = table        ? effects_table()
                           : sweep_file ? sweep::sweep_schema().dump(2) + "\n"
                                        : scene_schema().dump(2) + "\n";
  std::fputs(text.c_str(), stdout);
  return kExitOk;
}

}  // namespace

Command schema_command() {
  return {"schema", "print the JSON Schema of a scene or a sweep file (from the declarations)",
          cmd_schema};
}

}  // namespace amoeba
