# The musclesim Python module (pybind11, Debian's pybind11-dev), built into build/python/ and
# installed into the interpreter's site-packages by `cmake --install`. cmake/setup.sh names the
# interpreter (Debian's python3, whose NumPy and pytest it installs) with -DPython_EXECUTABLE.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
    message(STATUS "musclesim Python module: not built (no pybind11; cmake/setup.sh installs "
                   "Debian's pybind11-dev, python3-dev, python3-numpy and python3-pytest)")
    return()
endif()
message(STATUS "musclesim Python module: for ${Python_EXECUTABLE} (${Python_VERSION})")

pybind11_add_module(musclesim_python src/musclesim_module.cpp)
set_target_properties(musclesim_python PROPERTIES
    OUTPUT_NAME musclesim
    MUSCLESIM_SHARED_MATH ON # LAPACK and BLAS as shared libraries (cmake/StaticApp.cmake)
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(musclesim_python PRIVATE musclesim::sweep musclesim::plugin musclesim::io)
musclesim_set_warnings(musclesim_python)
install(FILES musclesim.pyi DESTINATION ${Python_SITEARCH})
install(TARGETS musclesim_python LIBRARY DESTINATION ${Python_SITEARCH})
# The type hints beside the module in the build tree too, for editors pointed at it.
configure_file(musclesim.pyi ${PROJECT_BINARY_DIR}/python/musclesim.pyi COPYONLY)

if(MUSCLESIM_BUILD_TESTS)
    add_test(NAME python.pytest
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MUSCLESIM_APP=$<TARGET_FILE:musclesim>;MUSCLESIM_MODELS_DIR=${PROJECT_SOURCE_DIR}/models")
endif()
