# Talks to the engine only through the `amoeba run` executable and its files.
file(GLOB AMOEBA_SWEEP_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(amoeba_sweep STATIC ${AMOEBA_SWEEP_SOURCES})
target_include_directories(amoeba_sweep PUBLIC ${CMAKE_SOURCE_DIR}
                           PRIVATE ${CMAKE_SOURCE_DIR}/engine ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(amoeba_sweep PUBLIC amoeba_analysis SQLite::SQLite3
                      nlohmann_json::nlohmann_json Threads::Threads PRIVATE amoeba_warnings)
