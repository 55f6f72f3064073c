find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area; every *_test.cpp in the folder joins it.
function(amoeba_test_area area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(amoeba_${area}_tests ${sources})
  target_include_directories(amoeba_${area}_tests PRIVATE ${CMAKE_SOURCE_DIR}/engine
                             ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(amoeba_${area}_tests PRIVATE ${ARGN} GTest::gtest_main amoeba_warnings)
  target_compile_definitions(amoeba_${area}_tests PRIVATE
      AMOEBA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AMOEBA_BINARY="$<TARGET_FILE:amoeba>"
      AMOEBA_BUILD_DIR="${CMAKE_BINARY_DIR}" AMOEBA_CMAKE="${CMAKE_COMMAND}")
  add_dependencies(amoeba_${area}_tests amoeba)
  gtest_discover_tests(amoeba_${area}_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endfunction()

amoeba_test_area(engine amoeba_engine)
amoeba_test_area(analysis amoeba_analysis)
amoeba_test_area(sweep amoeba_sweep)

if(AMOEBA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
