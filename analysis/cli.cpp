// The `amoeba analyze` subcommand: one run file in, one JSON document on stdout.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "analysis/analyze.hpp"
#include "analysis/input_error.hpp"
#include "app/command.hpp"
#include "input/one_line.hpp"
#include "io/h5.hpp"

namespace amoeba {
namespace {

constexpr const char* kUsage =
    "usage: amoeba analyze RUN.h5 [--window SECONDS]\n"
    "  Classifies the motility of a run over the last SECONDS of simulated time (default 1000;\n"
    "  the whole run if shorter) and prints the result as JSON on stdout.\n";

int bad_input(const std::string& message) {
  std::fprintf(stderr, "amoeba analyze: %s\n", one_line(message).c_str());
  return kExitBadInput;
}

int run_analyze(int argc, char** argv) {
  analysis::Thresholds th;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(kUsage, stdout);
      return kExitOk;
    }
    if (!std::strcmp(argv[i], "--window")) {
      if (i + 1 >= argc) return bad_input("--window needs a number of seconds");
      char* end = nullptr;
      th.window = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(th.window > 0))
        return bad_input(std::string("--window: not a positive number: ") + argv[i]);
    } else if (argv[i][0] == '-') {
      return bad_input(std::string("unknown option ") + argv[i] + " (see --help)");
    } else if (path.empty()) {
      path = argv[i];
    } else {
      return bad_input("one run file at a time");
    }
  }
  if (path.empty()) return bad_input("no run file given (see --help)");
  try {
    std::cout << analysis::analyze_run(path, th).to_json().dump(2) << '\n';
    return kExitOk;
  } catch (const analysis::InputError& e) {
    return bad_input(path + ": " + e.what());
  } catch (const h5::Error& e) {
    return bad_input(path + ": " + e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "amoeba analyze: %s: %s\n", path.c_str(), e.what());
    return kExitFailure;
  }
}

}  // namespace

std::vector<Command> analysis_commands() {
  return {{"analyze", "classify the motility of a run file (JSON on stdout)", run_analyze}};
}

}  // namespace amoeba
