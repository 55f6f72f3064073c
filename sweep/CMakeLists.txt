# Runs the engine only through the `amoeba run` executable and its files; links it for the
# scene validator (every point is checked as `amoeba run` would load it before anything is
# written) and the table of accuracy presets (an unstable point re-runs at the next finer one).
file(GLOB AMOEBA_SWEEP_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(amoeba_sweep STATIC ${AMOEBA_SWEEP_SOURCES})
add_dependencies(amoeba_sweep amoeba_version)
target_include_directories(amoeba_sweep PUBLIC ${CMAKE_SOURCE_DIR}
                           PRIVATE ${CMAKE_SOURCE_DIR}/engine ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(amoeba_sweep PUBLIC amoeba_analysis amoeba_engine amoeba_input amoeba_presets SQLite::SQLite3
                      nlohmann_json::nlohmann_json Threads::Threads PRIVATE amoeba_warnings)

# The database schema and the plot scripts travel inside the binary, so an installed `amoeba`
# needs neither the source tree nor a path guess. Editing either file re-runs CMake.
set(AMOEBA_SWEEP_SQL_FILE ${CMAKE_SOURCE_DIR}/schemas/sweep.sql)
set(AMOEBA_PLOT_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/plot_phase_diagram.py)
set(AMOEBA_ACCURACY_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/plot_accuracy.py)
set(AMOEBA_RUN_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/plot_run.py)
set(AMOEBA_RD_PERIOD_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/plot_rd_period.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${AMOEBA_SWEEP_SQL_FILE} ${AMOEBA_PLOT_PY_FILE} ${AMOEBA_ACCURACY_PY_FILE}
             ${AMOEBA_RUN_PY_FILE} ${AMOEBA_RD_PERIOD_PY_FILE})
file(READ ${AMOEBA_SWEEP_SQL_FILE} AMOEBA_SWEEP_SQL)
file(READ ${AMOEBA_PLOT_PY_FILE} AMOEBA_PLOT_PY)
file(READ ${AMOEBA_ACCURACY_PY_FILE} AMOEBA_ACCURACY_PY)
file(READ ${AMOEBA_RUN_PY_FILE} AMOEBA_RUN_PY)
file(READ ${AMOEBA_RD_PERIOD_PY_FILE} AMOEBA_RD_PERIOD_PY)
configure_file(embedded.hpp.in ${CMAKE_BINARY_DIR}/generated/amoeba/sweep_embedded.hpp @ONLY)
