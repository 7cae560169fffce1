cmake_minimum_required(VERSION 3.21)
project(musclesim
    VERSION 0.1.0
    DESCRIPTION "Millard 2012 equilibrium muscles and activation dynamics as Simbody force elements"
    LANGUAGES CXX)

# Tests, benchmarks and the app are built when musclesim is the top-level project; a parent that
# pulls musclesim in with add_subdirectory gets only the library unless it asks for more.
option(MUSCLESIM_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(MUSCLESIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(MUSCLESIM_BUILD_APPS "Build the musclesim command-line app" ${PROJECT_IS_TOP_LEVEL})
option(MUSCLESIM_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(MUSCLESIM_BUILD_PYTHON "Build the Python module (needs pybind11)" ${PROJECT_IS_TOP_LEVEL})
# Extra compile options for the tests' and the app's own files, after the build type's: the sanitize
# preset compiles them at -O0 (the library keeps -O1), which halves their build under the
# sanitizers and leaves the tests' run time as it was, since what they run is the library's code.
set(MUSCLESIM_TEST_AND_APP_COMPILE_OPTIONS "" CACHE STRING
    "Extra compile options for the tests' and the app's own files (e.g. -O0)")

if(PROJECT_IS_TOP_LEVEL)
    if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
        set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
    endif()
    set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
    set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

find_package(Simbody CONFIG REQUIRED)
# Simbody's shared libraries when it has them (Debian's package), else its static ones (the Release
# build cmake/setup.sh makes: static linking halves the app's start-up time).
if(TARGET SimTKsimbody)
    set(MUSCLESIM_SIMBODY_TARGETS SimTKsimbody SimTKmath SimTKcommon)
elseif(TARGET SimTKsimbody_static)
    set(MUSCLESIM_SIMBODY_TARGETS SimTKsimbody_static SimTKmath_static SimTKcommon_static)
else()
    message(FATAL_ERROR "Simbody in ${Simbody_DIR} has neither shared nor static library targets")
endif()
include(${PROJECT_SOURCE_DIR}/cmake/SimbodyBuildFlavor.cmake)
musclesim_detect_simbody_flavor()

# tinyxml2 (Debian libtinyxml2-dev, or the static build cmake/setup.sh makes) parses .osim files.
find_package(tinyxml2 CONFIG REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/StaticApp.cmake)
if(MUSCLESIM_BUILD_APPS)
    musclesim_prepare_static_app(MUSCLESIM_APP_IS_STATIC)
    if(MUSCLESIM_APP_IS_STATIC)
        message(STATUS "musclesim app: linked statically (-static-pie)")
    else()
        message(STATUS "musclesim app: linked dynamically: ${MUSCLESIM_APP_IS_STATIC_REASON}")
    endif()
endif()

include(${PROJECT_SOURCE_DIR}/cmake/MusclesimWarnings.cmake)

add_subdirectory(plugin)

if(MUSCLESIM_BUILD_APPS)
    add_subdirectory(apps)
endif()

if(MUSCLESIM_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

if(MUSCLESIM_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()

if(MUSCLESIM_BUILD_PYTHON AND MUSCLESIM_BUILD_APPS)
    add_subdirectory(python)
endif()

if(MUSCLESIM_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()
