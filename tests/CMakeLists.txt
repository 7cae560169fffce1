# GoogleTest suites, one executable per unit, registered with CTest through gtest_discover_tests.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_library(musclesim_test_support STATIC support/CsvTable.cpp)
target_include_directories(musclesim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(musclesim_test_support PUBLIC
    MUSCLESIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data" MUSCLESIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_features(musclesim_test_support PUBLIC cxx_std_17)

function(musclesim_add_test name)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE musclesim::plugin musclesim::io musclesim_test_support
                                          GTest::gtest GTest::gtest_main)
    musclesim_set_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

musclesim_add_test(ActivationDynamicsTest)
musclesim_add_test(ExcitationTest)
musclesim_add_test(CurveReferenceTest)
musclesim_add_test(CurveInvariantsTest)
musclesim_add_test(CurveParameterValidationTest)
musclesim_add_test(SegmentedQuinticBezierCurveTest)
musclesim_add_test(MillardMuscleReferenceTest)
musclesim_add_test(MillardMuscleTest)
musclesim_add_test(ArmSimulationReferenceTest)
musclesim_add_test(BogackiShampineIntegratorTest)
musclesim_add_test(IntegratorChoiceTest)
musclesim_add_test(StiffnessSwitchingIntegratorTest)
musclesim_add_test(MuscleForceTest)
musclesim_add_test(ModelSpecTest)
musclesim_add_test(OsimReaderTest)
musclesim_add_test(StoTest)
musclesim_add_test(ArmEquationsTest)
musclesim_add_test(EquilibriumGridTest)
musclesim_add_test(FuzzCorpusTest)
musclesim_add_test(RobustnessSweepTest)
target_include_directories(RobustnessSweepTest PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
target_compile_definitions(FuzzCorpusTest PRIVATE MUSCLESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(ArmEquationsTest PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
musclesim_add_test(AppCliTest)
target_compile_definitions(AppCliTest PRIVATE MUSCLESIM_APP="$<TARGET_FILE:musclesim>")
add_dependencies(AppCliTest musclesim)

# The embedding example runs and reproduces OpenSim's initial fiber force of the study arm.
add_test(NAME example.embed_muscle COMMAND musclesim_embed_example)
set_tests_properties(example.embed_muscle PROPERTIES
    PASS_REGULAR_EXPRESSION "t = 0.0 s  elbow 1.5708 rad  activation 0.0500  fiber force 2.961 N")

add_subdirectory(package)

# The demo runs and says what it made; no subcommand is an error. (`run` and `study` are covered
# by AppCliTest.)
add_test(NAME app.demo COMMAND musclesim demo --out-dir ${CMAKE_CURRENT_BINARY_DIR}/app_demo)
set_tests_properties(app.demo PROPERTIES PASS_REGULAR_EXPRESSION "Wrote .*demo_curves.csv")
add_test(NAME app.no_subcommand COMMAND musclesim)
set_tests_properties(app.no_subcommand PROPERTIES WILL_FAIL TRUE)
