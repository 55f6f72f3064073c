# A room's include path shows the rooms it may use and no other (tests/CMakeLists.txt, test
# rooms.arrows.*). Preprocesses, with the include path of the room's own library target, one
# header of the room itself (must pass: the path is the real one) and one header of every room
# it must not use (each must fail because the file is not found there).
# In: CXX, INCLUDES and IMPLICIT (the compiler's own include folders, left out as CMake leaves
# them out of a compile line), |-separated; OWN (a header); FORBIDDEN (|-separated headers); WORK.
cmake_minimum_required(VERSION 3.20)  # IN_LIST
string(REPLACE "|" ";" includes "${INCLUDES}")
string(REPLACE "|" ";" implicit "${IMPLICIT}")
string(REPLACE "|" ";" forbidden "${FORBIDDEN}")
set(flags -std=c++20 -E -o /dev/null)
list(REMOVE_DUPLICATES includes)
foreach(dir ${includes})
  if(NOT dir IN_LIST implicit)
    list(APPEND flags -I${dir})
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORK})

function(preprocess header result_var error_var)
  string(MAKE_C_IDENTIFIER "${header}" name)
  file(WRITE ${WORK}/${name}.cpp "#include \"${header}\"\n")
  execute_process(COMMAND ${CXX} ${flags} ${WORK}/${name}.cpp
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  set(${result_var} ${rc} PARENT_SCOPE)
  set(${error_var} "${err}" PARENT_SCOPE)
endfunction()

preprocess(${OWN} rc err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the room's own header ${OWN} does not preprocess:\n${err}")
endif()
foreach(header ${forbidden})
  preprocess(${header} rc err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${header} is visible here: a wrong arrow would compile")
  endif()
  string(FIND "${err}" "${header}: No such file" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${header} failed for another reason than its absence:\n${err}")
  endif()
  message(STATUS "refused, as it must be: ${header}")
endforeach()
