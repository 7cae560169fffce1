# GoogleTest suites, one executable per unit, registered with CTest through gtest_discover_tests.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

add_library(musclesim_test_support STATIC support/CsvTable.cpp)
target_include_directories(musclesim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(musclesim_test_support PUBLIC
    MUSCLESIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_compile_features(musclesim_test_support PUBLIC cxx_std_17)

function(musclesim_add_test name)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE musclesim::plugin musclesim_test_support
                                          GTest::gtest GTest::gtest_main)
    musclesim_set_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

musclesim_add_test(ActivationDynamicsTest)
musclesim_add_test(CurveReferenceTest)
musclesim_add_test(CurveInvariantsTest)
musclesim_add_test(CurveParameterValidationTest)
musclesim_add_test(SegmentedQuinticBezierCurveTest)

add_subdirectory(package)
