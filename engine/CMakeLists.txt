# HDF5 helpers: shared with analysis/, which must not link the solver itself.
add_library(amoeba_h5 STATIC io/h5.cpp)
target_include_directories(amoeba_h5 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(amoeba_h5 SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(amoeba_h5 PUBLIC ${HDF5_C_LIBRARIES} PRIVATE amoeba_warnings)

# Text from outside (scene and sweep files): bounded JSON parsing, one-line messages. Shared
# with analysis/, which must not link the solver.
add_library(amoeba_input STATIC input/atomic_file.cpp input/json_parse.cpp input/one_line.cpp
            input/input_error.cpp input/format.cpp)
target_include_directories(amoeba_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(amoeba_input PUBLIC nlohmann_json::nlohmann_json PRIVATE amoeba_warnings)

# The command interface every room's commands implement (cli/command.hpp: Command, exit codes;
# cli/command_line.hpp: CLI11 parsing under that contract). Header-only, below every room.
add_library(amoeba_cli INTERFACE)
target_include_directories(amoeba_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(amoeba_cli INTERFACE amoeba_input CLI11::CLI11)

# The accuracy presets' table (plain data): the engine applies it, the sweep escalates along it.
add_library(amoeba_presets STATIC scene/preset_table.cpp)
target_include_directories(amoeba_presets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(amoeba_presets PRIVATE amoeba_warnings)

file(GLOB AMOEBA_ENGINE_SOURCES CONFIGURE_DEPENDS
     core/*.cpp effects/*.cpp scene/*.cpp io/*.cpp)
list(REMOVE_ITEM AMOEBA_ENGINE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/io/h5.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scene/preset_table.cpp)
add_library(amoeba_engine_objects STATIC ${AMOEBA_ENGINE_SOURCES})
add_dependencies(amoeba_engine_objects amoeba_version)
target_include_directories(amoeba_engine_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(amoeba_engine_objects PUBLIC amoeba_h5 amoeba_input amoeba_presets
                      PkgConfig::FFTW3 Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE amoeba_warnings)

target_compile_options(amoeba_engine_objects PRIVATE ${AMOEBA_KERNEL_FLAGS})

# What everything links: the whole archive, because each effect registers itself from a static
# initialiser in its own file, which nothing references by name (a plain static library would
# leave those files out of the link, and their effects out of the registry).
add_library(amoeba_engine INTERFACE)
target_link_libraries(amoeba_engine INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,amoeba_engine_objects>")
