// The `amoeba analyze` subcommand: one run file in, one JSON document on stdout.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "analysis/analyze.hpp"
#include "app/command.hpp"
#include "app/command_line.hpp"
#include "input/input_error.hpp"
#include "input/one_line.hpp"
#include "io/h5.hpp"

namespace amoeba {
namespace {

constexpr const char* kDescription =
    "amoeba analyze RUN.h5 [--window SECONDS]\n\n"
    "Classifies the motility of a run over the last SECONDS of simulated time and prints the\n"
    "result as JSON on stdout.";

int bad_input(const std::string& message) {
  std::fprintf(stderr, "amoeba analyze: %s\n", one_line(message).c_str());
  return kExitBadInput;
}

int run_analyze(int argc, char** argv) {
  analysis::Thresholds th;
  std::string path;
  CLI::App app(kDescription, "amoeba analyze");
  app.add_option("run", path, "the run file (schemas/run-file.md)")->required()->type_name("RUN.h5");
  app.add_option("--window", th.window,
                 "seconds of simulated time at the end of the run (the whole run if shorter)")
      ->type_name("SECONDS")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            return end != text.c_str() && *end == '\0' && v > 0 ? ""
                                                                 : "must be a number > 0, got " + text;
          },
          "SECONDS"));
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  try {
    std::cout << analysis::analyze_run(path, th).to_json().dump(2) << '\n';
    return kExitOk;
  } catch (const InputError& e) {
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
