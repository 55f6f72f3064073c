// libFuzzer: a checkpoint.h5 as `amoeba run --resume` reads it (the corpus is made on a 16 x 16
// grid, so the state here is one too). Every input must end in a restored state or h5::Error,
// on which the runner starts afresh.
#include "core/state.hpp"
#include "fuzz_input.hpp"
#include "io/checkpoint.hpp"
#include "io/h5.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = amoeba::fuzz::write_input(data, size, "checkpoint.h5");
  static amoeba::State state(amoeba::Grid(16, 16.0), 2.0);
  amoeba::OutputProgress progress;
  try {
    amoeba::read_checkpoint(path, state, progress);
  } catch (const amoeba::h5::Error&) {
  }
  return 0;
}
