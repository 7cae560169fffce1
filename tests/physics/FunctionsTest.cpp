// The excitation functions' rules beyond OpenSim's reference tables: ControlLinear's steps and
// extrapolation (a ControlSetController's reading of a controls file), the knots at which
// functions jump, and the validation every function does at construction.

#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/functions/ClosedFormFunctions.h"
#include "musclesim/physics/functions/ControlLinear.h"
#include "musclesim/physics/functions/PiecewiseFunctions.h"
#include "musclesim/physics/functions/SimmSpline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace musclesim {
namespace {

TEST(ControlLinear, LinearBetweenNodesAndExtrapolatedBeyondThem) {
    const ControlLinear control({0.0, 1.0, 3.0}, {0.2, 0.6, 0.2}, {});
    EXPECT_DOUBLE_EQ(control.calcValue(0.5), 0.4);
    EXPECT_DOUBLE_EQ(control.calcValue(2.0), 0.4);
    EXPECT_DOUBLE_EQ(control.calcValue(-1.0), -0.2); // the first two nodes' line
    EXPECT_DOUBLE_EQ(control.calcValue(4.0), 0.0);   // the last two nodes' line
    EXPECT_DOUBLE_EQ(control.calcDerivative(4.0), -0.2);
    EXPECT_TRUE(control.getDiscontinuityTimes().empty());
    const ControlLinear held({0.0, 1.0, 3.0}, {0.2, 0.6, 0.2}, {false, false});
    EXPECT_EQ(held.calcValue(-1.0), 0.2);
    EXPECT_EQ(held.calcValue(4.0), 0.2);
    EXPECT_EQ(held.calcDerivative(4.0), 0.0);
}

TEST(ControlLinear, StepsTakeTheRightNodesValue) {
    // CMC's convention: v_{i+1} on (t_i, t_{i+1}], v_i exactly at t_i.
    const ControlLinear steps({0.0, 1.0, 3.0}, {0.2, 0.6, 0.9}, {true, true});
    EXPECT_EQ(steps.calcValue(0.0), 0.2);
    EXPECT_EQ(steps.calcValue(0.5), 0.6);
    EXPECT_EQ(steps.calcValue(1.0), 0.6);
    EXPECT_EQ(steps.calcValue(1.0000001), 0.9);
    EXPECT_EQ(steps.calcValue(5.0), 0.9); // no extrapolation with steps
    EXPECT_EQ(steps.calcValue(-5.0), 0.2);
    EXPECT_EQ(steps.getDiscontinuityTimes(), (std::vector<double>{0.0, 1.0, 3.0}));
}

TEST(PiecewiseConstant, JumpsAtEveryKnotButTheFirst) {
    const PiecewiseConstantFunction f({0.0, 2.0, 3.0, 5.5}, {0.4, 0.9, 0.35, 0.7});
    EXPECT_EQ(f.getDiscontinuityTimes(), (std::vector<double>{2.0, 3.0, 5.5}));
    EXPECT_EQ(f.calcValue(2.5), 0.9); // the left knot's value held
    EXPECT_EQ(f.calcValue(-1.0), 0.4);
    EXPECT_EQ(f.calcValue(9.0), 0.7);
    const MultiplierFunction scaled(std::make_shared<PiecewiseConstantFunction>(f), 2.0);
    EXPECT_EQ(scaled.getDiscontinuityTimes(), f.getDiscontinuityTimes());
    EXPECT_EQ(scaled.calcValue(2.5), 1.8);
}

/// The message of the InvalidParameterError `make` throws, or "" if none.
template <class Make> std::string refusalOf(Make&& make) {
    try {
        make();
    } catch (const InvalidParameterError& e) {
        return e.what();
    }
    return "";
}

TEST(FunctionValidation, EachFunctionRefusesWhatItCannotEvaluate) {
    EXPECT_EQ(refusalOf([] { SimmSpline({0.0}, {1.0}); }),
              "SimmSpline: 1 points; it needs at least 2 (a spline needs two points)");
    EXPECT_EQ(refusalOf([] {
                  PiecewiseLinearFunction({0.0, std::nan("")}, {1.0, 2.0});
              }),
              "PiecewiseLinearFunction: x[1] = nan is out of range; allowed: a finite time in s");
    EXPECT_EQ(refusalOf([] { ControlLinear({}, {}, {}); }),
              "ControlLinear: 0 points; it needs at least 1 (a control needs a node)");
    EXPECT_EQ(refusalOf([] { PolynomialFunction(std::vector<double>{}); }),
              "PolynomialFunction: coefficients is empty; it needs at least one value");
    EXPECT_EQ(refusalOf([] {
                  SineFunction({1.0, INFINITY, 0.0, 0.0});
              }),
              "Sine: omega = inf is out of range; allowed: a finite value in rad/s");
    EXPECT_EQ(refusalOf([] { MultiplierFunction(nullptr, 1.0); }),
              "MultiplierFunction: function is missing; it multiplies one");
    EXPECT_EQ(refusalOf([] {
                  LinearFunction({1.0, std::nan("")});
              }),
              "LinearFunction: coefficients[1] = nan is out of range; allowed: a finite value");
    // A valid function of each kind constructs (the refusals above are not blanket ones).
    EXPECT_EQ(refusalOf([] { SimmSpline({0.0, 1.0}, {1.0, 2.0}); }), "");
}

TEST(PolynomialFunction, DerivativeIsTheDerivativePolynomial) {
    const PolynomialFunction f({0.001, -0.02, 0.1, 0.3}); // highest power first
    for (double t : {-1.0, 0.0, 2.5}) {
        EXPECT_DOUBLE_EQ(f.calcValue(t), ((0.001 * t - 0.02) * t + 0.1) * t + 0.3);
        EXPECT_DOUBLE_EQ(f.calcDerivative(t), (3 * 0.001 * t - 2 * 0.02) * t + 0.1);
    }
}

} // namespace
} // namespace musclesim
