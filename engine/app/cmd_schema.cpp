// `amoeba schema`: the JSON Schema of a scene, generated from the declarations of every scene
// section and effect (scene/scene_schema.hpp). schemas/scene.schema.json is its output.
#include <cstdio>
#include <string>

#include "cli/command.hpp"
#include "cli/command_line.hpp"
#include "scene/scene_schema.hpp"

namespace amoeba {
namespace {

int cmd_schema(int argc, char** argv) {
  bool table = false;
  CLI::App app(
      "amoeba schema [--effects-table]\n\n"
      "Prints the JSON Schema of a scene (schemas/scene.schema.json is this output), made from "
      "the\noptions each scene section and each effect declares.",
      "amoeba schema");
  app.add_flag("--effects-table", table, "print README's effect table (Markdown) instead");
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  const std::string text = table ? effects_table() : scene_schema().dump(2) + "\n";
  std::fputs(text.c_str(), stdout);
  return kExitOk;
}

}  // namespace

Command schema_command() {
  return {"schema", "print the JSON Schema of a scene (from the declarations)", cmd_schema};
}

}  // namespace amoeba
