// Every excitation function, read from the XML OpenSim 4.5.2 wrote for it and evaluated on
// OpenSim's own grid (-2 to 12 s every 5 ms, then each knot and knot ± 1e-9 s): values and first
// derivatives against OpenSim's (data/functions/, see data/README.md).

#include "support/CsvTable.h"

#include "musclesim/io/OsimReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace musclesim {
namespace {

struct FunctionCase {
    const char* name; ///< data/functions/<name>.{xml,csv}
};

// musclesim evaluates each function in OpenSim's operation order (and the GCV spline through the
// same Simbody code): every value measured equal to the last bit, derivatives within an ulp or
// two (1.1e-16 of the step's, 1.4e-14 of the default step's ~94 1/s). The bound, relative to
// max(1, |value|), allows a few ulps for a compiler that contracts multiply-adds into FMA, nothing
// more: a formula that differs from OpenSim's shows at 1e-13 and beyond.
constexpr double kTolerance = 1e-15;

void PrintTo(const FunctionCase& c, std::ostream* os) {
    *os << c.name;
}

class FunctionReference : public ::testing::TestWithParam<FunctionCase> {};

TEST_P(FunctionReference, MatchesOpenSimsValuesAndDerivatives) {
    const FunctionCase& c = GetParam();
    const std::string stem = test::dataPath("functions/") + c.name;
    const auto function = io::readOsimFunctionFile(stem + ".xml");
    const auto table = test::CsvTable::read(stem + ".csv");
    const auto t = table.getColumn("t");
    const auto value = table.getColumn("value");
    const auto derivative = table.getColumn("first_derivative");
    ASSERT_GT(t.size(), 2800u); // the grid and the knots
    double worst_value = 0.0, worst_derivative = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const double v = function->calcValue(t[i]);
        const double d = function->calcDerivative(t[i]);
        worst_value = std::max(worst_value, std::abs(v - value[i]));
        worst_derivative = std::max(worst_derivative, std::abs(d - derivative[i]));
        ASSERT_NEAR(v, value[i], kTolerance * std::max(1.0, std::abs(value[i]))) << "t = " << t[i];
        ASSERT_NEAR(d, derivative[i], kTolerance * std::max(1.0, std::abs(derivative[i])))
            << "t = " << t[i];
    }
    std::cout << "[ measured ] " << c.name << ": value " << worst_value << ", derivative "
              << worst_derivative << "\n";
}

INSTANTIATE_TEST_SUITE_P(
    OpenSimFunctions, FunctionReference,
    ::testing::Values(FunctionCase{"constant"}, FunctionCase{"step"}, FunctionCase{"step_default"},
                      FunctionCase{"linear"}, FunctionCase{"polynomial"}, FunctionCase{"sine"},
                      FunctionCase{"multiplier_sine"}, FunctionCase{"piecewise_linear"},
                      FunctionCase{"piecewise_constant_3"}, FunctionCase{"piecewise_constant_4"},
                      FunctionCase{"piecewise_constant_5"}, FunctionCase{"piecewise_constant_6"},
                      FunctionCase{"piecewise_constant_7"}, FunctionCase{"piecewise_constant_8"},
                      FunctionCase{"piecewise_constant_9"}, FunctionCase{"piecewise_constant_10"},
                      FunctionCase{"piecewise_constant_11"}, FunctionCase{"simm_spline"},
                      FunctionCase{"simm_spline_2pts"}, FunctionCase{"simm_spline_3pts"},
                      FunctionCase{"gcv_spline_degree1"}, FunctionCase{"gcv_spline_degree3"},
                      FunctionCase{"gcv_spline_degree5"}, FunctionCase{"gcv_spline_degree5_6pts"},
                      FunctionCase{"gcv_spline_degree7"}),
    [](const ::testing::TestParamInfo<FunctionCase>& c) { return std::string(c.param.name); });

} // namespace
} // namespace musclesim
