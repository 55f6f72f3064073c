# The sweep, in rooms: one static library per folder, declared below in dependency order. Runs
# the engine only through the `amoeba run` executable and its files; links it for the scene
# validator (every point is checked as `amoeba run` would load it before anything is written)
# and the table of accuracy presets (an unstable point re-runs at the next finer one).
#
# A room's include path shows only itself and the rooms it USES (and what those show): its
# headers are reached through ${CMAKE_BINARY_DIR}/rooms/sweep-ROOM/sweep/ROOM, a link to the
# folder, never through the source root. An include of a room it does not use fails to compile
# (tests/rooms: the arrows test proves it for every pair), and a room can only use rooms
# declared before it, so the arrows cannot form a cycle.
set_property(GLOBAL PROPERTY AMOEBA_SWEEP_ROOMS "")  # in dependency order

function(amoeba_sweep_room room)
  cmake_parse_arguments(ROOM "" "" "USES;LINKS" ${ARGN})
  set(target amoeba_sweep_${room})
  set(view ${CMAKE_BINARY_DIR}/rooms/sweep-${room})
  file(MAKE_DIRECTORY ${view}/sweep)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${room} ${view}/sweep/${room} SYMBOLIC)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${view})
  get_property(declared GLOBAL PROPERTY AMOEBA_SWEEP_ROOMS)
  set(used "")
  foreach(other ${ROOM_USES})
    if(NOT other IN_LIST declared)
      message(FATAL_ERROR "sweep/${room} uses sweep/${other}, which is not declared before it")
    endif()
    list(APPEND used amoeba_sweep_${other})
  endforeach()
  target_link_libraries(${target} PUBLIC ${used} ${ROOM_LINKS} PRIVATE amoeba_warnings)
  set_property(TARGET ${target} PROPERTY AMOEBA_ROOM_USES "${ROOM_USES}")
  set_property(GLOBAL APPEND PROPERTY AMOEBA_SWEEP_ROOMS ${room})
endfunction()

# The database schema and the plot scripts travel inside the binary, so an installed `amoeba`
# needs neither the source tree nor a path guess. Editing either file re-runs CMake. Only the
# rooms that embed one see the generated header.
set(AMOEBA_SWEEP_SQL_FILE ${CMAKE_SOURCE_DIR}/schemas/sweep.sql)
set(AMOEBA_PLOT_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/report/plot_phase_diagram.py)
set(AMOEBA_ACCURACY_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/study/plot_accuracy.py)
set(AMOEBA_RUN_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/report/plot_run.py)
set(AMOEBA_RD_PERIOD_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/report/plot_rd_period.py)
set(AMOEBA_CHEMOTAXIS_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/report/plot_chemotaxis.py)
set(AMOEBA_CLAIMS_FILE ${CMAKE_CURRENT_SOURCE_DIR}/claims/paper-claims.json)
set(AMOEBA_FIGURE_CHECK_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/report/figure_check.py)
set(AMOEBA_CLASS_STYLE_PY_FILE ${CMAKE_CURRENT_SOURCE_DIR}/report/class_style.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${AMOEBA_SWEEP_SQL_FILE} ${AMOEBA_PLOT_PY_FILE} ${AMOEBA_ACCURACY_PY_FILE}
             ${AMOEBA_RUN_PY_FILE} ${AMOEBA_RD_PERIOD_PY_FILE} ${AMOEBA_CHEMOTAXIS_PY_FILE}
             ${AMOEBA_CLAIMS_FILE}
             ${AMOEBA_FIGURE_CHECK_PY_FILE} ${AMOEBA_CLASS_STYLE_PY_FILE})
file(READ ${AMOEBA_SWEEP_SQL_FILE} AMOEBA_SWEEP_SQL)
file(READ ${AMOEBA_PLOT_PY_FILE} AMOEBA_PLOT_PY)
file(READ ${AMOEBA_ACCURACY_PY_FILE} AMOEBA_ACCURACY_PY)
file(READ ${AMOEBA_RUN_PY_FILE} AMOEBA_RUN_PY)
file(READ ${AMOEBA_RD_PERIOD_PY_FILE} AMOEBA_RD_PERIOD_PY)
file(READ ${AMOEBA_CHEMOTAXIS_PY_FILE} AMOEBA_CHEMOTAXIS_PY)
file(READ ${AMOEBA_CLAIMS_FILE} AMOEBA_CLAIMS_JSON)
file(READ ${AMOEBA_FIGURE_CHECK_PY_FILE} AMOEBA_FIGURE_CHECK_PY)
file(READ ${AMOEBA_CLASS_STYLE_PY_FILE} AMOEBA_CLASS_STYLE_PY)
set(AMOEBA_SWEEP_EMBEDDED_DIR ${CMAKE_BINARY_DIR}/generated-sweep)
configure_file(embedded.hpp.in ${AMOEBA_SWEEP_EMBEDDED_DIR}/amoeba/sweep_embedded.hpp @ONLY)

# Child processes, their process groups, signals, scratch folders, embedded Python scripts.
amoeba_sweep_room(process LINKS Threads::Threads)
# The sweep file: its points, their ids, the whole check before anything is written.
amoeba_sweep_room(plan LINKS amoeba_analysis amoeba_engine amoeba_input amoeba_presets
                  nlohmann_json::nlohmann_json)
# The database: SQLite, the points and their attempts, queries.
amoeba_sweep_room(store USES plan LINKS SQLite::SQLite3)
# One attempt of points as a process of its own (`amoeba task`): task.json in, result.json out.
amoeba_sweep_room(task USES plan process LINKS amoeba_cli)
# Where tasks run: this machine's pool, or Slurm.
amoeba_sweep_room(backends USES store process)
# Adaptive refinement of the kC x k_sigma grid.
amoeba_sweep_room(refine USES store)
# The loop: recovery, launching, the retry policy, ETA, progress, status, the lock.
amoeba_sweep_room(orchestrator USES backends task refine store plan process LINKS amoeba_cli)
# Labels a person gives finished points: the labelling server and the labelled set's export.
amoeba_sweep_room(labels USES store LINKS amoeba_cli PkgConfig::HTTPLIB)
# What a database shows: phase diagram, run plots, HTML report (and the labelling page, whose
# choices are the labels room's), the run-length check.
amoeba_sweep_room(report USES store labels process LINKS amoeba_cli)
# The paper's claims as data, evaluated on sweep databases (`amoeba claims`).
amoeba_sweep_room(claims USES store LINKS amoeba_analysis)
# README and results/ remade from the committed result tables (`amoeba publish`).
amoeba_sweep_room(publish USES claims store)
# The accuracy study (`amoeba bench accuracy`).
amoeba_sweep_room(study USES plan process)
# The command-line glue: argument parsing of every sweep command, above every room.
amoeba_sweep_room(cli USES orchestrator backends report publish claims labels refine study task store plan
                  process
                  LINKS amoeba_cli)

add_dependencies(amoeba_sweep_orchestrator amoeba_version)  # amoeba/version.hpp
add_dependencies(amoeba_sweep_cli amoeba_version)
add_dependencies(amoeba_sweep_report amoeba_version)  # a report names the build that drew it
# process writes the shared modules (figure_check.py, class_style.py) beside every script it runs.
foreach(room process store report claims study)
  target_include_directories(amoeba_sweep_${room} PRIVATE ${AMOEBA_SWEEP_EMBEDDED_DIR})
endforeach()

# Everything of the sweep below its commands: what the tests and the fuzz harness link.
add_library(amoeba_sweep INTERFACE)
get_property(rooms GLOBAL PROPERTY AMOEBA_SWEEP_ROOMS)
foreach(room ${rooms})
  if(NOT room STREQUAL "cli")
    target_link_libraries(amoeba_sweep INTERFACE amoeba_sweep_${room})
  endif()
endforeach()
