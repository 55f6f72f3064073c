// libFuzzer: a run.h5 as `amoeba analyze` reads it. Every input must end in a result or in
// InputError / h5::Error (both exit 2 in the CLI).
#include "analysis/analyze.hpp"
#include "input/input_error.hpp"
#include "fuzz_input.hpp"
#include "io/h5.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = amoeba::fuzz::write_input(data, size, "run.h5");
  try {
    (void)amoeba::analysis::analyze_run(path, amoeba::analysis::Thresholds{}).to_json().dump();
  } catch (const amoeba::InputError&) {
  } catch (const amoeba::h5::Error&) {
  }
  return 0;
}
