# Google Benchmark programs: built by default, never part of the test run (no add_test here).
find_package(benchmark CONFIG REQUIRED)

add_executable(musclesim_physics_benchmark PhysicsBenchmark.cpp)
target_link_libraries(musclesim_physics_benchmark PRIVATE musclesim::plugin benchmark::benchmark)
musclesim_set_warnings(musclesim_physics_benchmark)

add_executable(musclesim_simulation_benchmark SimulationBenchmark.cpp)
target_link_libraries(musclesim_simulation_benchmark PRIVATE musclesim::plugin musclesim::io
                      benchmark::benchmark)
target_include_directories(musclesim_simulation_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(musclesim_simulation_benchmark PRIVATE
    MUSCLESIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    MUSCLESIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
musclesim_set_warnings(musclesim_simulation_benchmark)

# The random robustness sweep (issue: reliability); its 200-case subset is a test.
add_executable(musclesim_robustness_sweep RobustnessSweep.cpp)
target_link_libraries(musclesim_robustness_sweep PRIVATE musclesim::plugin)
target_include_directories(musclesim_robustness_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests)
musclesim_set_warnings(musclesim_robustness_sweep)

# What a reflex, and its transmission delay, cost in a stretch-test run.
add_executable(musclesim_reflex_benchmark ReflexBenchmark.cpp)
target_link_libraries(musclesim_reflex_benchmark PRIVATE musclesim::plugin benchmark::benchmark)
musclesim_set_warnings(musclesim_reflex_benchmark)
