# The composition root: the engine's own commands and main(), which gathers every room's command
# list. Depends on every room; nothing depends on it.
file(GLOB AMOEBA_APP_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(amoeba ${AMOEBA_APP_SOURCES})
add_dependencies(amoeba amoeba_version)
set_target_properties(amoeba PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(amoeba PRIVATE amoeba_engine amoeba_analysis amoeba_sweep_cli amoeba_cli
                      amoeba_warnings)

# What an `amoeba` needs besides itself lives in share/amoeba beside it (scene/data_dirs.hpp).
# In the build tree that folder links to the sources, so `amoeba profiles make` still writes the
# committed profiles; an install copies it under PREFIX/share/amoeba.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/amoeba)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/results/profiles ${CMAKE_BINARY_DIR}/share/amoeba/profiles
     SYMBOLIC)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/engine/scenes ${CMAKE_BINARY_DIR}/share/amoeba/scenes
     SYMBOLIC)
install(TARGETS amoeba RUNTIME DESTINATION bin)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/results/profiles/ DESTINATION share/amoeba/profiles
        FILES_MATCHING PATTERN "*.h5")
install(DIRECTORY ${CMAKE_SOURCE_DIR}/engine/scenes/ DESTINATION share/amoeba/scenes
        FILES_MATCHING PATTERN "*.json")
