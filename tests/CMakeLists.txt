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
