// libFuzzer: a sweep file as `amoeba sweep` reads it. Every input must end in a Plan or a
// amoeba::InputError; small plans are also expanded into their points (ids hash each scene).
#include "fuzz_input.hpp"
#include "sweep/plan/plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A base scene next to the input, for seeds that name "base": "base.json".
  static const bool base = [] {
    std::ofstream(amoeba::fuzz::scratch_dir() / "base.json")
        << R"({"domain": {"L": 16.0, "N": 16}, "eps": 2.0, "cell": {"R0": 5.0, "center": [8, 8]},)"
        << R"( "initial": {"levels": {"a": 1}}, "mechanics": {"kC": 0}, "time": {"end": 1}})";
    return true;
  }();
  (void)base;
  const std::string path = amoeba::fuzz::write_input(data, size, "sweep.json");
  try {
    const auto plan = amoeba::sweep::load_plan(path);
    std::size_t points = 1;
    for (const auto& axis : plan.axes) points *= axis.values.size();
    if (points <= 64) (void)plan.points();
  } catch (const amoeba::InputError&) {
  }
  return 0;
}
