// `amoeba run`: one scene, end to end.
#include <cstdio>
#include <cstring>
#include <string>

#include "app/command.hpp"
#include "scene/runner.hpp"

namespace amoeba {
namespace {

constexpr const char* kRunHelp =
    "usage: amoeba run SCENE.json --out DIR [--quiet]\n"
    "       amoeba run --resume DIR [--quiet]\n\n"
    "Runs a scene (schemas/scene.schema.json) and writes DIR/run.h5 (snapshots, time series;\n"
    "format in schemas/run-file.md), DIR/scene.json (the resolved scene), DIR/checkpoint.h5\n"
    "and DIR/run.xdmf (open in ParaView). Progress goes to stderr; --quiet silences it.\n"
    "--resume continues DIR from its last checkpoint, bit for bit as an uninterrupted run.\n\n"
    "exit codes: 0 finished, 2 invalid scene or arguments (nothing written), 3 stopped on a\n"
    "named instability (reason in run.h5 and on stderr), 4 stopped by SIGINT/SIGTERM after\n"
    "writing a checkpoint (resumable).\n";

int cmd_run(int argc, char** argv) {
  RunOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kRunHelp, stdout);
      return kExitOk;
    } else if (arg == "--quiet" || arg == "-q") {
      o.quiet = true;
    } else if ((arg == "--out" || arg == "--resume") && i + 1 < argc) {
      o.dir = argv[++i];
      o.resume = arg == "--resume";
    } else if (arg.rfind("--", 0) == 0) {
      std::fprintf(stderr, "amoeba run: unknown option %s (see --help)\n", arg.c_str());
      return kExitBadInput;
    } else if (o.scene_path.empty()) {
      o.scene_path = arg;
    } else {
      std::fprintf(stderr, "amoeba run: unexpected argument %s\n", arg.c_str());
      return kExitBadInput;
    }
  }
  if (o.dir.empty() || (o.resume == !o.scene_path.empty())) {
    std::fprintf(stderr, "amoeba run: give SCENE.json --out DIR, or --resume DIR (see --help)\n");
    return kExitBadInput;
  }
  return run_scene(o);
}

}  // namespace

Command profiles_command();  // engine/app/cmd_profiles.cpp
Command bench_command();     // engine/app/cmd_bench.cpp

std::vector<Command> engine_commands() {
  return {{"run", "run one scene into an output directory (HDF5)", cmd_run}, profiles_command(),
          bench_command()};
}

}  // namespace amoeba
