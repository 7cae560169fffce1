# GoogleTest suites, one executable per unit, registered with CTest through gtest_discover_tests.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_library(musclesim_test_support STATIC support/CsvTable.cpp)
target_include_directories(musclesim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(musclesim_test_support PUBLIC
    MUSCLESIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data" MUSCLESIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_features(musclesim_test_support PUBLIC cxx_std_17)

# Simbody.h and gtest.h precompiled once for all the tests below (each is one file, and parsing
# Simbody.h alone takes ~10 s of each, 15 s under the sanitizers): an object library whose only
# job is to own the precompiled header, with the same flags as the tests.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/precompiled_headers.cpp
     CONTENT "// Owns the tests' precompiled headers (tests/CMakeLists.txt).\n")
add_library(musclesim_test_precompiled_headers OBJECT
            ${CMAKE_CURRENT_BINARY_DIR}/precompiled_headers.cpp)
target_link_libraries(musclesim_test_precompiled_headers PRIVATE musclesim::plugin GTest::gtest)
target_precompile_headers(musclesim_test_precompiled_headers PRIVATE <Simbody.h> <gtest/gtest.h>)
musclesim_set_warnings(musclesim_test_precompiled_headers) # -Wpedantic changes predefined macros
# As the tests below: -O0 would change a predefined macro too (__OPTIMIZE__).
target_compile_options(musclesim_test_precompiled_headers PRIVATE
                       ${MUSCLESIM_TEST_AND_APP_COMPILE_OPTIONS})

# musclesim_add_test(<layer> <name>): tests/<layer>/<name>.cpp against the whole library.
function(musclesim_add_test layer name)
    add_executable(${name} ${layer}/${name}.cpp)
    target_link_libraries(${name} PRIVATE musclesim::plugin musclesim::io musclesim_test_support
                                          GTest::gmock GTest::gtest GTest::gtest_main)
    target_precompile_headers(${name} REUSE_FROM musclesim_test_precompiled_headers)
    target_compile_options(${name} PRIVATE ${MUSCLESIM_TEST_AND_APP_COMPILE_OPTIONS})
    musclesim_set_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# The physics core's tests link musclesim::physics alone and are compiled without Simbody's
# include directories: with the physics target itself, they make "the physics core does not use
# Simbody" a build error to break, not a convention.
function(musclesim_add_physics_test name)
    add_executable(${name} physics/${name}.cpp)
    target_compile_options(${name} PRIVATE ${MUSCLESIM_TEST_AND_APP_COMPILE_OPTIONS})
    target_link_libraries(${name} PRIVATE musclesim::physics musclesim_test_support
                                          GTest::gtest GTest::gtest_main)
    musclesim_set_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(test ActivationDynamicsTest ExcitationTest CurveReferenceTest CurveInvariantsTest
        CurveParameterValidationTest SegmentedQuinticBezierCurveTest MillardMuscleReferenceTest
        MillardMuscleTest EquilibriumGridTest FunctionsTest CoordinateLimitTest ReflexLawTest
        RampAndHoldTest ThelenForceLengthCurvesTest ThelenForceVelocityTest
        ThelenMuscleTest ThelenMuscleReferenceTest)
    musclesim_add_physics_test(${test})
endforeach()
# Every public base and physics header compiles on its own against musclesim::physics alone.
file(GLOB_RECURSE physics_headers RELATIVE ${PROJECT_SOURCE_DIR}/plugin/include
     ${PROJECT_SOURCE_DIR}/plugin/include/musclesim/base/*.h
     ${PROJECT_SOURCE_DIR}/plugin/include/musclesim/physics/*.h)
set(physics_header_sources)
foreach(header ${physics_headers})
    string(MAKE_C_IDENTIFIER ${header} stem)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/physics_headers/${stem}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n")
    list(APPEND physics_header_sources ${source})
endforeach()
add_library(musclesim_physics_headers_check OBJECT ${physics_header_sources})
target_link_libraries(musclesim_physics_headers_check PRIVATE musclesim::physics)

musclesim_add_test(simbody MuscleForceTest)
musclesim_add_test(simbody ThelenMuscleForceTest)
musclesim_add_test(simbody Arm26MomentArmsTest)
musclesim_add_test(simbody ConditionalPathPointTest)
musclesim_add_test(simbody MovingPathPointTest)
musclesim_add_test(simbody CoordinateLimitForceTest)
musclesim_add_test(simbody DelayedSensorTest)
musclesim_add_test(simbody PrescribedAngleMotionTest)
musclesim_add_test(model ModelSpecTest)
musclesim_add_test(model PinTreeDynamicsTest)
musclesim_add_test(model FunctionBasedJointTest)
musclesim_add_test(model HotPathAllocationTest)
musclesim_add_test(integrators BogackiShampineIntegratorTest)
musclesim_add_test(integrators IntegratorContractTest)
musclesim_add_test(integrators BogackiShampineRosenbrockIntegratorTest)
musclesim_add_test(integrators StiffnessSwitchingPolicyTest)
musclesim_add_test(simulation ArmSimulationReferenceTest)
musclesim_add_test(simulation Arm26ReferenceTest)
musclesim_add_test(simulation AccuracyMeaningTest)
musclesim_add_test(simulation ArmEquationsTest)
musclesim_add_test(simulation ReflexSimulationTest)
musclesim_add_test(simulation ClinicalStretchTest)
musclesim_add_test(simulation PendulumDropTest)
musclesim_add_test(simulation RobustnessSweepTest)
musclesim_add_test(simulation RunLimitsTest)
musclesim_add_test(simulation FlexorExtensorTest)
musclesim_add_test(io OsimReaderTest)
musclesim_add_test(io StoTest)
musclesim_add_test(io ForwardToolTest)
musclesim_add_test(io AtomicFileTest)
musclesim_add_test(io InputFileTest)
musclesim_add_test(io FuzzCorpusTest)
musclesim_add_test(io LocaleTest)
musclesim_add_test(io FunctionReferenceTest)
musclesim_add_test(io OsimWriterTest)
musclesim_add_test(io OsimUpgradeTest)
musclesim_add_test(io Arm26RefusalsTest)
musclesim_add_test(io ModelListingTest)
musclesim_add_test(io AnimationTest)
musclesim_add_test(io ReflexTextTest)
target_compile_definitions(FuzzCorpusTest PRIVATE MUSCLESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
musclesim_add_test(app AppCliTest)
target_compile_definitions(AppCliTest PRIVATE MUSCLESIM_APP="$<TARGET_FILE:musclesim>")
add_dependencies(AppCliTest musclesim)
musclesim_add_test(sweep SweepPlanTest)
target_link_libraries(SweepPlanTest PRIVATE musclesim::sweep)
musclesim_add_test(sweep SweepRunnerTest)
target_link_libraries(SweepRunnerTest PRIVATE musclesim::sweep)
musclesim_add_test(sweep SweepSummaryTest)
target_link_libraries(SweepSummaryTest PRIVATE musclesim::sweep)
musclesim_add_test(sweep SweepShardsTest)
target_link_libraries(SweepShardsTest PRIVATE musclesim::sweep)
target_compile_definitions(SweepShardsTest PRIVATE MUSCLESIM_APP="$<TARGET_FILE:musclesim>")
add_dependencies(SweepShardsTest musclesim)

# The embedding example runs and reproduces OpenSim's initial fiber force of the study arm.
add_test(NAME example.embed_muscle COMMAND musclesim_embed_example)
set_tests_properties(example.embed_muscle PROPERTIES
    PASS_REGULAR_EXPRESSION "t = 0.0 s  elbow 1.5708 rad  activation 0.0500  fiber force 2.961 N")

add_subdirectory(package)

# The demo runs and says what it made; no subcommand is an error. (`run` and `study` are covered
# by AppCliTest.)
add_test(NAME app.demo COMMAND musclesim demo --out-dir ${CMAKE_CURRENT_BINARY_DIR}/app_demo)
set_tests_properties(app.demo PROPERTIES PASS_REGULAR_EXPRESSION "Wrote .*demo_curves.csv and .*demo_thelen_curves.csv")
add_test(NAME app.no_subcommand COMMAND musclesim)
set_tests_properties(app.no_subcommand PROPERTIES WILL_FAIL TRUE)

# The repository checks (tests/repository/): every #include against docs/ARCHITECTURE.md's layer
# table, every cited path against the repository, and the test that each check catches what it
# exists to catch (a violation planted in a copy of the tree). They run with the interpreter the
# Python module is built for (cmake/setup.sh names Debian's, which has pytest) when one is named.
if(Python_EXECUTABLE AND NOT Python3_EXECUTABLE)
    set(Python3_EXECUTABLE "${Python_EXECUTABLE}")
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    add_test(NAME repository.layers
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/repository/check_layers.py
                     ${PROJECT_SOURCE_DIR})
    add_test(NAME repository.references
             COMMAND ${Python3_EXECUTABLE}
                     ${CMAKE_CURRENT_SOURCE_DIR}/repository/check_references.py ${PROJECT_SOURCE_DIR})
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                    RESULT_VARIABLE musclesim_no_pytest OUTPUT_QUIET ERROR_QUIET)
    if(musclesim_no_pytest EQUAL 0)
        add_test(NAME repository.checks_catch_planted_violations
                 COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                         ${CMAKE_CURRENT_SOURCE_DIR}/repository)
    else()
        message(STATUS "musclesim: repository.checks_catch_planted_violations not registered "
                       "(no pytest for ${Python3_EXECUTABLE})")
    endif()
    # The command-line fuzzer (fuzz/cli_fuzz.py) on 300 of its cases, the same each time; CI
    # runs every case (.ci/run).
    if(TARGET musclesim)
        add_test(NAME app.cli_fuzz
                 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/fuzz/cli_fuzz.py
                         --app $<TARGET_FILE:musclesim> --repo ${PROJECT_SOURCE_DIR}
                         --cases 300 --seed 1 --jobs 1)
        set_tests_properties(app.cli_fuzz PROPERTIES TIMEOUT 600)
    endif()
else()
    message(STATUS "musclesim: the repository checks need a Python 3 interpreter; not registered")
endif()
