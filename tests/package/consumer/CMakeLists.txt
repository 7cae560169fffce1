# A stand-in for an embedder's project: links musclesim::plugin found either way.
cmake_minimum_required(VERSION 3.21)
project(musclesim_consumer LANGUAGES CXX)

set(MUSCLESIM_CONSUME "find_package" CACHE STRING "find_package or add_subdirectory")
if(MUSCLESIM_CONSUME STREQUAL "add_subdirectory")
    # As docs/EMBEDDING.md recommends: only the libraries linked below are built.
    add_subdirectory(${MUSCLESIM_SOURCE_DIR} musclesim EXCLUDE_FROM_ALL)
else()
    find_package(musclesim 0.1 CONFIG REQUIRED)
endif()

add_executable(musclesim_consumer main.cpp)
target_link_libraries(musclesim_consumer PRIVATE musclesim::plugin)

# The documented embedding example, built exactly as an embedder would build it.
add_executable(musclesim_embed_example ${EXAMPLE_SOURCE})
target_link_libraries(musclesim_embed_example PRIVATE musclesim::plugin)
