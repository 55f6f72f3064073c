#pragma once
// Where the program's shared data lives (the stored initial profiles, the shipped scenes):
// share/amoeba beside the executable, which the build tree links to the sources, or in the
// executable's install prefix (PREFIX/bin/amoeba finds PREFIX/share/amoeba). Nothing depends on
// the directory the program was built in or is run from.
#include <string>

namespace amoeba {

// Named initial profiles: $AMOEBA_PROFILES, else share/amoeba/profiles.
std::string profiles_dir();
// The shipped scenes (profile_NAME.json among them): share/amoeba/scenes.
std::string scenes_dir();

}  // namespace amoeba
