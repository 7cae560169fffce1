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

pybind11_add_module(musclesim_python
    src/musclesim_module.cpp src/ClinicalTestBindings.cpp src/ForwardBindings.cpp src/Model.cpp src/ModelBindings.cpp
    src/Result.cpp src/SweepBindings.cpp)
set_target_properties(musclesim_python PROPERTIES
    OUTPUT_NAME musclesim
    MUSCLESIM_SHARED_MATH ON # LAPACK and BLAS as shared libraries (cmake/StaticApp.cmake)
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(musclesim_python PRIVATE musclesim::sweep musclesim::plugin musclesim::io)
# The module exports only its init function. Without this the static archives linked into it
# (musclesim's and Simbody's) export their ~23,000 symbols, so every call between their functions
# goes through the procedure linkage table, as if another library could replace the callee: that
# made a simulation ~12% slower than the same run in a program (python/benchmark_overhead.py).
target_link_options(musclesim_python PRIVATE LINKER:--exclude-libs,ALL LINKER:-Bsymbolic)
musclesim_set_warnings(musclesim_python)
# Relative to the install prefix, so `cmake --install --prefix DIR` keeps it under DIR: with the
# default prefix /usr/local that is where Debian's python3 imports local packages from.
set(MUSCLESIM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the Python module goes, relative to CMAKE_INSTALL_PREFIX")
install(FILES musclesim.pyi DESTINATION ${MUSCLESIM_PYTHON_INSTALL_DIR} COMPONENT python)
install(TARGETS musclesim_python LIBRARY DESTINATION ${MUSCLESIM_PYTHON_INSTALL_DIR}
        COMPONENT python)
# The type hints beside the module in the build tree too, for editors pointed at it.
configure_file(musclesim.pyi ${PROJECT_BINARY_DIR}/python/musclesim.pyi COPYONLY)

if(MUSCLESIM_BUILD_TESTS)
    add_test(NAME python.pytest
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    # `cmake --install` puts an importable module under the prefix given, and nowhere else.
    set(install_dir ${PROJECT_BINARY_DIR}/python-install-test)
    add_test(NAME python.install
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${install_dir}
                     -DSITE=${install_dir}/${MUSCLESIM_PYTHON_INSTALL_DIR}
                     -DPYTHON=${Python_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake)
    set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MUSCLESIM_APP=$<TARGET_FILE:musclesim>;MUSCLESIM_MODELS_DIR=${PROJECT_SOURCE_DIR}/models")
endif()
