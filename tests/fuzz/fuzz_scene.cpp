// libFuzzer: a scene file as `amoeba run` reads it. Every input must end in a Scene or an
// InputError; small grids also build the Simulation, which validates the effects' options.
#include <cstdlib>

#include "fuzz_input.hpp"
#include "scene/reader.hpp"
#include "scene/scene.hpp"
#include "scene/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // No shipped profiles: a scene naming one is refused instead of loading megabytes.
  static const bool env = (setenv("AMOEBA_PROFILES", amoeba::fuzz::scratch_dir().c_str(), 1), true);
  (void)env;
  const std::string path = amoeba::fuzz::write_input(data, size, "scene.json");
  try {
    const amoeba::Scene scene = amoeba::load_scene_file(path);
    if (scene.grid.N <= 32) amoeba::Simulation sim(scene);
  } catch (const amoeba::InputError&) {
  } catch (const amoeba::Instability&) {
  }
  return 0;
}
