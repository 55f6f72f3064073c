# libFuzzer harnesses (tests/fuzz/run.sh builds and runs them); each links only the library
# whose loader it feeds.
set(AMOEBA_FUZZ_TARGETS scene sweep run_file run_values checkpoint)
foreach(name ${AMOEBA_FUZZ_TARGETS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE amoeba_warnings)
endforeach()
target_link_libraries(fuzz_scene PRIVATE amoeba_engine)
target_link_libraries(fuzz_checkpoint PRIVATE amoeba_engine)
target_link_libraries(fuzz_sweep PRIVATE amoeba_sweep)
target_link_libraries(fuzz_run_file PRIVATE amoeba_analysis)
target_link_libraries(fuzz_run_values PRIVATE amoeba_analysis)
# Its inputs are edit scripts applied to the committed run files.
target_compile_definitions(fuzz_run_values PRIVATE
    AMOEBA_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_file")
target_include_directories(fuzz_sweep PRIVATE ${CMAKE_SOURCE_DIR})
