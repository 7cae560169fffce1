# cmake -DBUILD_DIR=... -DPREFIX=... -DSITE=... -DPYTHON=... -P InstallTest.cmake
# Installs the python component under PREFIX and imports the module from SITE, checking that it is
# the installed one (the build tree's is not on the path here).
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                        --component python
                RESULT_VARIABLE installed OUTPUT_QUIET)
if(NOT installed EQUAL 0)
    message(FATAL_ERROR "cmake --install --component python failed (${installed})")
endif()
# -P: not the working directory first on the path (the build tree's module is there).
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${SITE} ${PYTHON} -P -c
                        "import musclesim; print(musclesim.__file__)"
                OUTPUT_VARIABLE imported OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE ran)
if(NOT ran EQUAL 0 OR NOT imported MATCHES "^${SITE}/musclesim")
    message(FATAL_ERROR "the installed module did not import from ${SITE}: '${imported}'")
endif()
if(NOT EXISTS ${SITE}/musclesim.pyi)
    message(FATAL_ERROR "no type hints beside the installed module in ${SITE}")
endif()
file(REMOVE_RECURSE ${PREFIX})
message(STATUS "imported ${imported}")
