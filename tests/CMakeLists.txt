find_package(GTest REQUIRED)
include(GoogleTest)

# A test executable of the given sources, run by ctest with the given labels.
function(amoeba_test_executable name sources labels)
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/engine
                             ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}
                             ${CMAKE_CURRENT_SOURCE_DIR}/sweep)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main amoeba_warnings)
  target_compile_definitions(${name} PRIVATE
      AMOEBA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AMOEBA_BINARY="$<TARGET_FILE:amoeba>"
      AMOEBA_BUILD_DIR="${CMAKE_BINARY_DIR}" AMOEBA_CMAKE="${CMAKE_COMMAND}")
  add_dependencies(${name} amoeba)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${labels}")
endfunction()

# One test executable per area; every *_test.cpp in the folder joins it.
function(amoeba_test_area area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  if(sources)
    amoeba_test_executable(amoeba_${area}_tests "${sources}" ${area} ${ARGN})
  endif()
endfunction()

amoeba_test_area(engine amoeba_engine)
amoeba_test_area(analysis amoeba_analysis)
amoeba_test_area(sweep amoeba_sweep)
# The Slurm backend against a real single-node Slurm it starts and stops (`ctest -L slurm`).
amoeba_test_executable(amoeba_slurm_tests ${CMAKE_CURRENT_SOURCE_DIR}/sweep/slurm/slurm_test.cpp
                       slurm amoeba_sweep)

if(AMOEBA_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Every C++ source laid out by the committed .clang-format (setup.sh installs Debian's
# clang-format); a source that differs fails with clang-format's own diagnostics.
find_program(AMOEBA_CLANG_FORMAT clang-format)
if(NOT AMOEBA_CLANG_FORMAT)  # the test then fails, saying why, instead of the build
  set(AMOEBA_CLANG_FORMAT sh -c "echo 'clang-format is not installed (setup.sh installs it)'; exit 1" --)
endif()
file(GLOB_RECURSE amoeba_cxx_sources CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/engine/*.cpp ${CMAKE_SOURCE_DIR}/engine/*.hpp
     ${CMAKE_SOURCE_DIR}/analysis/*.cpp ${CMAKE_SOURCE_DIR}/analysis/*.hpp
     ${CMAKE_SOURCE_DIR}/sweep/*.cpp ${CMAKE_SOURCE_DIR}/sweep/*.hpp
     ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/*.hpp)
add_test(NAME SourcesFollowClangFormat
         COMMAND ${AMOEBA_CLANG_FORMAT} --dry-run --Werror --style=file ${amoeba_cxx_sources}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(SourcesFollowClangFormat PROPERTIES LABELS lint)

# The arrows between rooms, checked by the build: each room's library target has an include path
# that shows only the rooms it uses (sweep/CMakeLists.txt), so including a room above it fails to
# compile. These tests prove it for every pair: with the target's own include path, one header
# of the room preprocesses and one header of each room it must not use is not found.
get_property(amoeba_sweep_rooms GLOBAL PROPERTY AMOEBA_SWEEP_ROOMS)
function(amoeba_room_header out room)
  file(GLOB headers RELATIVE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/sweep/${room}/*.hpp)
  if(NOT headers)
    message(FATAL_ERROR "sweep/${room} has no header for the arrows test")
  endif()
  list(SORT headers)
  list(GET headers 0 first)
  set(${out} ${first} PARENT_SCOPE)
endfunction()
function(amoeba_room_closure out room)
  set(closure "")
  get_target_property(uses amoeba_sweep_${room} AMOEBA_ROOM_USES)
  foreach(other ${uses})
    amoeba_room_closure(below ${other})
    list(APPEND closure ${other} ${below})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set(${out} "${closure}" PARENT_SCOPE)
endfunction()
list(JOIN CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES "|" amoeba_implicit_includes)
function(amoeba_arrows_test name target own forbidden)
  list(JOIN forbidden "|" forbidden)
  add_test(NAME rooms.arrows.${name}
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
                   "-DINCLUDES=$<JOIN:$<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>,|>"
                   "-DIMPLICIT=${amoeba_implicit_includes}" -DOWN=${own}
                   -DFORBIDDEN=${forbidden}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/rooms/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/rooms/arrows.cmake)
  set_tests_properties(rooms.arrows.${name} PROPERTIES LABELS rooms)
endfunction()
set(amoeba_all_sweep_headers "")
foreach(room ${amoeba_sweep_rooms})
  amoeba_room_header(header ${room})
  list(APPEND amoeba_all_sweep_headers ${header})
endforeach()
amoeba_arrows_test(engine amoeba_engine_objects scene/runner.hpp
                   "analysis/analyze.hpp;${amoeba_all_sweep_headers}")
amoeba_arrows_test(analysis amoeba_analysis analysis/analyze.hpp "${amoeba_all_sweep_headers}")
foreach(room ${amoeba_sweep_rooms})
  amoeba_room_closure(allowed ${room})
  set(forbidden "")
  foreach(other ${amoeba_sweep_rooms})
    if(NOT other STREQUAL room AND NOT other IN_LIST allowed)
      amoeba_room_header(header ${other})
      list(APPEND forbidden ${header})
    endif()
  endforeach()
  amoeba_room_header(own ${room})
  if(forbidden)
    amoeba_arrows_test(sweep.${room} amoeba_sweep_${room} ${own} "${forbidden}")
  endif()
endforeach()

# Every number and table that README.md and results/*.md mark as published is what
# `amoeba publish` makes from the committed result tables (results/data/): a hand edit inside a
# marked part, or a table changed without publishing, fails here.
add_test(NAME publish.repository
         COMMAND $<TARGET_FILE:amoeba> publish --check --root ${CMAKE_SOURCE_DIR})
