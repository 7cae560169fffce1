# libFuzzer targets (clang only). The whole build must carry -fsanitize=fuzzer-no-link for
# coverage; cmake/fuzz.sh configures such a build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MUSCLESIM_BUILD_FUZZERS needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()
add_executable(musclesim_osim_fuzzer OsimReaderFuzzer.cpp)
target_link_libraries(musclesim_osim_fuzzer PRIVATE musclesim::io)
target_link_options(musclesim_osim_fuzzer PRIVATE -fsanitize=fuzzer)

# The corpus is also replayed by tests/FuzzCorpusTest in every ordinary build.
