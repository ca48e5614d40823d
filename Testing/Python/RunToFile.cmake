# Runs COMMAND with the ;-list ARGS, writes its stdout to STDOUT, fails on a
# non-zero exit (ctest's own COMMAND cannot redirect output).
get_filename_component(dir "${STDOUT}" DIRECTORY)
file(MAKE_DIRECTORY "${dir}")
execute_process(COMMAND "${COMMAND}" ${ARGS} OUTPUT_FILE "${STDOUT}" RESULT_VARIABLE rc)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "${COMMAND} failed with ${rc}")
endif ()
