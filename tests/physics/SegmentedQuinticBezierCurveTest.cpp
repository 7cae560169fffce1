// The segmented quintic Bézier curve on its own, against closed forms: Bernstein polynomials with
// X(u) = u, straight lines, and the u-solve on a curve whose x doubles back.

#include "musclesim/physics/curves/SegmentedQuinticBezierCurve.h"

#include <gtest/gtest.h>

#include "musclesim/base/ParameterError.h"

#include <cmath>
#include <vector>

namespace musclesim {
namespace {

/// Degree-5 Bernstein polynomial with control values p, and its first two derivatives in u.
struct Bernstein {
    std::array<double, 6> p;
    double value(double u) const {
        const double c[6] = {1, 5, 10, 10, 5, 1};
        double sum = 0;
        for (int i = 0; i < 6; ++i) {
            sum += c[i] * std::pow(1 - u, 5 - i) * std::pow(u, i) * p[i];
        }
        return sum;
    }
    double first(double u) const {
        const double c[5] = {1, 4, 6, 4, 1};
        double sum = 0;
        for (int i = 0; i < 5; ++i) {
            sum += 5 * c[i] * std::pow(1 - u, 4 - i) * std::pow(u, i) * (p[i + 1] - p[i]);
        }
        return sum;
    }
    double second(double u) const {
        const double c[4] = {1, 3, 3, 1};
        double sum = 0;
        for (int i = 0; i < 4; ++i) {
            sum += 20 * c[i] * std::pow(1 - u, 3 - i) * std::pow(u, i) *
                   (p[i + 2] - 2 * p[i + 1] + p[i]);
        }
        return sum;
    }
};

// Equally spaced x control points make X(u) = x0 + (x5 - x0) u exactly (linear precision of the
// Bernstein basis), so y(x) is the Bernstein polynomial of y at u = (x - x0) / (x5 - x0).
const QuinticBezierSegment kLinearInX{{0.0, 0.2, 0.4, 0.6, 0.8, 1.0},
                                      {0.0, 0.3, -0.2, 0.9, 1.4, 1.0}};

TEST(SegmentedQuinticBezierCurve, EvaluatesTheBernsteinPolynomial) {
    const SegmentedQuinticBezierCurve curve("test", {kLinearInX}, {0.0, 1.5, 1.0, -2.0}, false);
    const Bernstein y{kLinearInX.y};
    for (double u = 0.0; u <= 1.0; u += 0.0625) {
        const CurveValue v = curve.calcValueAndDerivatives(u);
        // Power basis vs Bernstein form of the same polynomial: ~1e-15 relative; 1e-13 for y''
        // whose terms reach ~100.
        EXPECT_NEAR(v.value, y.value(u), 1e-14) << u;
        EXPECT_NEAR(v.first_derivative, y.first(u), 1e-13) << u;
        EXPECT_NEAR(v.second_derivative, y.second(u), 1e-12) << u;
    }
}

TEST(SegmentedQuinticBezierCurve, IntegratesThePolynomialExactly) {
    const SegmentedQuinticBezierCurve curve("test", {kLinearInX}, {0.0, 1.5, 1.0, -2.0}, true);
    // ∫_0^1 of a Bernstein polynomial is the mean of its control values.
    double mean = 0;
    for (double p : kLinearInX.y) {
        mean += p / 6.0;
    }
    EXPECT_NEAR(curve.calcIntegral(1.0), mean, 4e-15); // a few ulps of O(1) sums
    // Beyond the end: the integral continues with the extrapolation line y = 1 - 2 (x - 1).
    EXPECT_NEAR(curve.calcIntegral(1.5), mean + 0.5 * 1.0 - 0.5 * 2.0 * 0.25, 4e-15);
    // Below the start: the line y = 1.5 (x - 0) integrates to 0.75 x^2 (negative direction).
    EXPECT_NEAR(curve.calcIntegral(-0.2), 0.75 * 0.04, 4e-15);
}

TEST(SegmentedQuinticBezierCurve, StraightLineControlPointsGiveAStraightLine) {
    // Unevenly spaced but collinear control points: X and Y are the same polynomial up to an
    // affine map, so y = 2x + 1 with y' = 2 and y'' = 0 whatever the u-solve does.
    const QuinticBezierSegment line{{0.0, 0.05, 0.05, 0.7, 0.7, 1.0},
                                    {1.0, 1.1, 1.1, 2.4, 2.4, 3.0}};
    const SegmentedQuinticBezierCurve curve("line", {line}, {1.0, 2.0, 3.0, 2.0}, false);
    for (double x = -0.5; x <= 1.5; x += 0.01) {
        const CurveValue v = curve.calcValueAndDerivatives(x);
        EXPECT_NEAR(v.value, 2 * x + 1, 1e-13) << x;
        EXPECT_NEAR(v.first_derivative, 2.0, 1e-11) << x;
        EXPECT_NEAR(v.second_derivative, 0.0, 1e-8) << x;
    }
}

TEST(SegmentedQuinticBezierCurve, ChoosesTheLaterSegmentAtAJointAndTheLastAtTheEnd) {
    const QuinticBezierSegment first{{0.0, 0.2, 0.4, 0.6, 0.8, 1.0}, {0, 0, 0, 0, 0, 0}};
    const QuinticBezierSegment second{{1.0, 1.2, 1.4, 1.6, 1.8, 2.0}, {0, 1, 1, 1, 1, 1}};
    const SegmentedQuinticBezierCurve curve("steps", {first, second}, {0, 0, 1, 0}, false);
    // At x = 1 the second segment's slope (5 at its start) is reported, not the first's (0).
    EXPECT_DOUBLE_EQ(curve.calcDerivative(1.0, 1), 5.0);
    EXPECT_DOUBLE_EQ(curve.calcValue(2.0), 1.0);
    EXPECT_EQ(curve.getNumSegments(), 2);
    EXPECT_EQ(curve.getDomainStart(), 0.0);
    EXPECT_EQ(curve.getDomainEnd(), 2.0);
}

TEST(SegmentedQuinticBezierCurve, SolvesANonMonotonicSegmentWithPlainNewton) {
    // x control points that step back (0.6 then 0.5): X(u) is still increasing here, but the
    // bisection safeguard is not applicable, so OpenSim's plain Newton path runs.
    const QuinticBezierSegment wiggly{{0.0, 0.3, 0.6, 0.5, 0.8, 1.0}, {0, 1, 2, 3, 4, 5}};
    const SegmentedQuinticBezierCurve curve("wiggly", {wiggly}, {0, 0, 5, 0}, false);
    const Bernstein x{wiggly.x}, y{wiggly.y};
    for (double u = 0.05; u < 1.0; u += 0.1) {
        EXPECT_NEAR(curve.calcValue(x.value(u)), y.value(u), 1e-12) << u;
    }
}

TEST(SegmentedQuinticBezierCurve, OnAFoldedSegmentReturnsARootOrSaysWhyNot) {
    // x doubles back so far that X(u) = x has up to three roots and X' vanishes twice: the plain
    // Newton may converge to any root or stall. Each answer must be Y at a true root of
    // X(u) = x, or an error that names the curve and x.
    const QuinticBezierSegment folded{{0.0, 1.5, 1.5, -0.5, -0.5, 1.0}, {0, 1, 2, 3, 4, 5}};
    const SegmentedQuinticBezierCurve curve("folded", {folded}, {0, 0, 5, 0}, false);
    const Bernstein x{folded.x}, y{folded.y};
    int solved = 0;
    for (double target = 0.05; target < 1.0; target += 0.05) {
        // Every root, by scanning u and bisecting each sign change.
        std::vector<double> root_values;
        for (int i = 0; i < 1000; ++i) {
            double lo = i / 1000.0, hi = (i + 1) / 1000.0;
            if ((x.value(lo) - target) * (x.value(hi) - target) > 0) {
                continue;
            }
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                ((x.value(lo) - target) * (x.value(mid) - target) <= 0 ? hi : lo) = mid;
            }
            root_values.push_back(y.value(0.5 * (lo + hi)));
        }
        try {
            const double value = curve.calcValue(target);
            double nearest = 1e300;
            for (double r : root_values) {
                nearest = std::min(nearest, std::abs(r - value));
            }
            // y' is at most ~1e3 near the folds; u solved to 2.2e-14 in x: 1e-9 is ample.
            EXPECT_LT(nearest, 1e-9) << "x = " << target;
            ++solved;
        } catch (const std::runtime_error& e) {
            EXPECT_EQ(
                std::string(e.what()).rfind("folded: could not solve the Bezier parameter at x = " +
                                                formatNumber(target),
                                            0),
                0u)
                << e.what();
        }
    }
    EXPECT_GT(solved, 0);
}

TEST(SegmentedQuinticBezierCurve, RejectsBadRequests) {
    const SegmentedQuinticBezierCurve curve("test", {kLinearInX}, {0, 0, 1, 0}, false);
    EXPECT_THROW(curve.calcDerivative(0.5, 3), std::invalid_argument);
    try {
        curve.calcDerivative(0.5, 0);
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "test: calcDerivative supports order 1 or 2, not 0");
    }
    EXPECT_THROW(SegmentedQuinticBezierCurve("empty", {}, {0, 0, 0, 0}, false),
                 std::invalid_argument);
}

TEST(SegmentedQuinticBezierCurve, ReturnsTheControlPointsItWasGiven) {
    const SegmentedQuinticBezierCurve curve("test", {kLinearInX}, {0, 0, 1, 0}, false);
    const auto segments = curve.getSegments();
    ASSERT_EQ(segments.size(), 1u);
    EXPECT_EQ(segments[0].x, kLinearInX.x);
    EXPECT_EQ(segments[0].y, kLinearInX.y);
}

} // namespace
} // namespace musclesim
