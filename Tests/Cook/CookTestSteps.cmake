# Shared by the lightfield_cook() script tests: run_step(what COMMAND...) runs a command, fails the test
# with its output when it fails, and leaves its output in `last_output` for the caller to inspect.
function(run_step what)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
    endif()
    set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()
