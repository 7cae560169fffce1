# cmake -P script: build and run tests/package/consumer against musclesim in mode MODE, with the
# parent build's compiler and linker flags (so a sanitized build links a sanitized consumer)
# (find_package: install the already-built tree under WORK_DIR/install first; add_subdirectory:
# point the consumer at the source tree). Fails with the failing step's output.
cmake_minimum_required(VERSION 3.21)

function(run_step description)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "${description} failed (${result}):\n${out}\n${err}")
    endif()
    set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(consumer_build ${WORK_DIR}/consumer-build)
if(MODE STREQUAL "find_package")
    run_step("installing musclesim"
        ${CMAKE_COMMAND} --install ${MUSCLESIM_BUILD_DIR} --prefix ${WORK_DIR}/install)
    set(configure_args -DCMAKE_PREFIX_PATH=${WORK_DIR}/install -DMUSCLESIM_CONSUME=find_package)
elseif(MODE STREQUAL "add_subdirectory")
    set(configure_args -DMUSCLESIM_SOURCE_DIR=${MUSCLESIM_SOURCE_DIR}
                       -DMUSCLESIM_CONSUME=add_subdirectory)
else()
    message(FATAL_ERROR "MODE must be find_package or add_subdirectory, not '${MODE}'")
endif()

run_step("configuring the consumer (${MODE})"
    ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${consumer_build}
        -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DEXAMPLE_SOURCE=${EXAMPLE_SOURCE}
        -DSimbody_DIR=${SIMBODY_DIR} "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
        "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}" ${configure_args})
run_step("building the consumer (${MODE})" ${CMAKE_COMMAND} --build ${consumer_build} --parallel 2)
run_step("running the consumer (${MODE})" ${consumer_build}/musclesim_consumer)
message(STATUS "${step_output}")
if(NOT step_output MATCHES "consumer ok")
    message(FATAL_ERROR "the consumer ran but did not report success:\n${step_output}")
endif()
run_step("running the embedding example (${MODE})" ${consumer_build}/musclesim_embed_example)
if(NOT step_output MATCHES "fiber force 2.961 N")
    message(FATAL_ERROR "the embedding example gave unexpected output:\n${step_output}")
endif()
