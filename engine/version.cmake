# Run at every build (cmake -P): writes the provenance header from `git describe`, touching it
# only when the text changes, so a rebuild after a commit or an edit records the engine it is
# (a configure-time value would go stale and a sweep would not see the engine change).
# In: SOURCE_DIR, TEMPLATE, OUT, BUILD_FLAGS.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE AMOEBA_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT AMOEBA_GIT_DESCRIBE)
  set(AMOEBA_GIT_DESCRIBE "unknown")
endif()
set(AMOEBA_BUILD_FLAGS "${BUILD_FLAGS}")
configure_file(${TEMPLATE} ${OUT} @ONLY)
