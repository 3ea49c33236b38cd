# Runs PROGRAM with ARGS ('|'-separated) in an empty WORKDIR and passes when it exits non-zero,
# says EXPECT on stderr, and leaves WORKDIR empty (no image, no temporary). With STATUS, the exit
# code must be that one (2: a bad option); with QUIET, stdout must be empty too (refused before
# anything was simulated: the report starts with the first step).
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
execute_process(COMMAND "${PROGRAM}" ${args} WORKING_DIRECTORY "${WORKDIR}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0)
  message(FATAL_ERROR "jelly_cube ${ARGS} exited 0; stdout:\n${out}")
endif()
if(DEFINED STATUS AND NOT status EQUAL STATUS)
  message(FATAL_ERROR "jelly_cube ${ARGS} exited ${status}, not ${STATUS}:\n${err}\n${out}")
endif()
string(FIND "${err}" "${EXPECT}" found)
if(found EQUAL -1)
  message(FATAL_ERROR "jelly_cube ${ARGS} (exit ${status}) did not say '${EXPECT}':\n${err}")
endif()
if(QUIET AND NOT out STREQUAL "")
  message(FATAL_ERROR "jelly_cube ${ARGS} (exit ${status}) ran before refusing:\n${out}")
endif()
file(GLOB left "${WORKDIR}/*")
if(left)
  message(FATAL_ERROR "jelly_cube ${ARGS} left files behind: ${left}")
endif()
message(STATUS "exit ${status}: ${err}")
file(REMOVE_RECURSE "${WORKDIR}")
