// libFuzzer: a scene file as `amoeba run` reads it. Every input must end in a Scene or an
// InputError. The Simulation is not built: its FFT plans would cut the rate a hundredfold.
#include <cstdlib>

#include "fuzz_input.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // No shipped profiles: a scene naming one is refused instead of loading megabytes.
  static const bool env = (setenv("AMOEBA_PROFILES", amoeba::fuzz::scratch_dir().c_str(), 1), true);
  (void)env;
  const std::string path = amoeba::fuzz::write_input(data, size, "scene.json");
  try {
    (void)amoeba::load_scene_file(path);
  } catch (const amoeba::InputError&) {
  }
  return 0;
}
