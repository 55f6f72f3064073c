cmake_minimum_required(VERSION 3.20)
project(amoeba LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

option(AMOEBA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AMOEBA_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(AMOEBA_FUZZ "Build the libFuzzer harnesses of tests/fuzz (CMAKE_CXX_COMPILER=clang++)" OFF)
if(AMOEBA_FUZZ)
  # Coverage and sanitizers for all our code; the harnesses link libFuzzer's main on top.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED CONFIG)  # header-only: the command lines of every subcommand
find_package(SQLite3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # the labelling server

# Warnings for our code only; third-party headers come in as SYSTEM includes.
add_library(amoeba_warnings INTERFACE)
target_compile_options(amoeba_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

# For the engine's per-cell loops: -O2 vectorises them only if it may add an epilogue loop (its
# "very cheap" model forbids that), evaluate both arms of a select (no FP trap handlers exist
# here) and skip errno after sqrt (never read). None changes a computed value: no
# reassociation, no contraction, the results are those of the scalar code.
# GCC's spelling; clang (the fuzz build) has its own cost model and takes only the last two.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(AMOEBA_KERNEL_FLAGS -fvect-cost-model=dynamic -fno-trapping-math -fno-math-errno)
else()
  set(AMOEBA_KERNEL_FLAGS -fno-trapping-math -fno-math-errno)
endif()
list(JOIN AMOEBA_KERNEL_FLAGS " " AMOEBA_KERNEL_FLAGS_STRING)

# Vector width. With AVX2 the per-cell loops handle 4 doubles a vector instead of SSE2's 2 (a
# motile run about 1.3x faster, results/performance-motile.md). Element-wise arithmetic gives
# the same bits at any width and contraction into FMAs (which would not) is off, so a run's
# fields do not depend on this choice. "auto": x86-64-v3 if this machine runs it; "portable":
# the compiler's baseline (e.g. for a cluster whose nodes lack AVX2: a binary built with
# x86-64-v3 stops there with "Illegal instruction"); anything else is passed to -march.
set(AMOEBA_ARCH auto CACHE STRING "Target instruction set: auto, portable or a -march value")
set(amoeba_march "")
if(AMOEBA_ARCH STREQUAL "auto")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  check_cxx_source_runs("
    int main() {
      __builtin_cpu_init();
      return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") &&
             __builtin_cpu_supports(\"bmi2\") ? 0 : 1;
    }" AMOEBA_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(AMOEBA_RUNS_X86_64_V3)
    set(amoeba_march x86-64-v3)
  endif()
elseif(NOT AMOEBA_ARCH STREQUAL "portable")
  set(amoeba_march ${AMOEBA_ARCH})
endif()
set(amoeba_arch_flags -ffp-contract=off)
if(amoeba_march)
  list(APPEND amoeba_arch_flags -march=${amoeba_march})
endif()
add_compile_options(${amoeba_arch_flags})
list(JOIN amoeba_arch_flags " " amoeba_arch_flags)
message(STATUS "amoeba: instruction set ${amoeba_march} (AMOEBA_ARCH=${AMOEBA_ARCH})")

set(AMOEBA_BUILD_FLAGS "${CMAKE_BUILD_TYPE} ${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS_RELEASE} ${amoeba_arch_flags} (engine: ${AMOEBA_KERNEL_FLAGS_STRING})")
# Provenance: git describe + build type/flags, baked into every run file and database row;
# regenerated at every build (engine/version.cmake), so it never names an older commit.
set(AMOEBA_VERSION_HPP ${CMAKE_BINARY_DIR}/generated/amoeba/version.hpp)
add_custom_target(amoeba_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DTEMPLATE=${CMAKE_SOURCE_DIR}/engine/version.hpp.in -DOUT=${AMOEBA_VERSION_HPP}
          "-DBUILD_FLAGS=${AMOEBA_BUILD_FLAGS}" -P ${CMAKE_SOURCE_DIR}/engine/version.cmake
  BYPRODUCTS ${AMOEBA_VERSION_HPP}
  COMMENT "provenance: git describe"
  VERBATIM)

add_subdirectory(engine)
add_subdirectory(analysis)
add_subdirectory(sweep)
add_subdirectory(engine/app)

if(AMOEBA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(AMOEBA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
