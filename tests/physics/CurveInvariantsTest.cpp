// Properties every Millard curve must have whatever OpenSim's tables say: anchors, the spec's
// independently computed sample values, monotonicity, C1 continuity at every joint, derivatives
// against central differences, and the energy integral against numerical quadrature.

#include "musclesim/physics/curves/ActiveForceLengthCurve.h"
#include "musclesim/physics/curves/FiberForceLengthCurve.h"
#include "musclesim/physics/curves/ForceVelocityInverseCurve.h"
#include "musclesim/physics/curves/TendonForceLengthCurve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace musclesim {
namespace {

ActiveForceLengthCurve activeForceLength(double minimum_value) {
    ActiveForceLengthParameters p;
    p.minimum_value = minimum_value;
    return ActiveForceLengthCurve(p);
}

ForceVelocityCurve undampedForceVelocity() {
    ForceVelocityParameters p;
    p.concentric_slope_at_vmax = 0.125;
    p.eccentric_slope_at_vmax = 0.075;
    return ForceVelocityCurve(p);
}

ForceVelocityInverseCurve muscleInverse() {
    return ForceVelocityInverseCurve(ForceVelocityInverseCurve::forMuscle({}));
}

/// Every curve in every configuration the muscle uses, for the property tests.
std::vector<std::shared_ptr<SegmentedQuinticBezierCurve>> allCurves() {
    return {std::make_shared<ActiveForceLengthCurve>(activeForceLength(0.0)),
            std::make_shared<ActiveForceLengthCurve>(activeForceLength(0.1)),
            std::make_shared<ForceVelocityCurve>(),
            std::make_shared<ForceVelocityCurve>(undampedForceVelocity()),
            std::make_shared<ForceVelocityInverseCurve>(muscleInverse()),
            std::make_shared<ForceVelocityInverseCurve>(),
            std::make_shared<FiberForceLengthCurve>(),
            std::make_shared<TendonForceLengthCurve>()};
}

// ---- Anchors -----------------------------------------------------------------------------------

TEST(CurveAnchors, HoldExactly) {
    // Each anchor is a segment end point given to the construction, so it holds to rounding.
    constexpr double kTol = 1e-14; // a few ulps of O(1) numbers
    const auto fl = activeForceLength(0.0);
    EXPECT_NEAR(fl.calcValue(1.0), 1.0, kTol);
    EXPECT_NEAR(fl.calcDerivative(1.0, 1), 0.0, kTol);
    const ForceVelocityCurve fv;
    EXPECT_NEAR(fv.calcValue(0.0), 1.0, kTol);
    EXPECT_NEAR(fv.calcDerivative(0.0, 1), 5.0, 1e-12); // slope = the isometric_slope
    EXPECT_NEAR(fv.calcValue(-1.0), 0.0, kTol);
    EXPECT_NEAR(fv.calcValue(1.0), 1.4, kTol);
    const auto fv_inv = muscleInverse();
    EXPECT_NEAR(fv_inv.calcValue(1.0), 0.0, kTol);
    EXPECT_NEAR(fv_inv.calcDerivative(1.0, 1), 1.0 / 5.0, 1e-13);
    const TendonForceLengthCurve fse;
    EXPECT_EQ(fse.calcValue(1.0), 0.0);            // zero at slack
    EXPECT_EQ(fse.calcValue(0.99), 0.0);           // and while slack
    EXPECT_NEAR(fse.calcValue(1.049), 1.0, 1e-13); // 1 at strain_at_one_norm_force (on the line)
    const FiberForceLengthCurve fpe;
    EXPECT_EQ(fpe.calcValue(1.0), 0.0);
    EXPECT_NEAR(fpe.calcValue(1.7), 1.0, kTol);
}

// ---- The spec's self-check values (computed by hand from docs/PHYSICS.md §3, not by OpenSim)
// -----------------

struct SpecSample {
    std::string curve;
    double x, y, dydx;
};

TEST(CurveSpecSamples, AgreeWithIndependentEvaluation) {
    // The spec gives 12 significant digits; 1e-11 is half a unit in the last.
    constexpr double kTol = 1e-11;
    const auto fl0 = activeForceLength(0.0), fl1 = activeForceLength(0.1);
    const ForceVelocityCurve fv;
    const auto fv_undamped = undampedForceVelocity();
    const auto fv_inv = muscleInverse();
    const FiberForceLengthCurve fpe;
    const TendonForceLengthCurve fse;
    const std::vector<std::pair<const SegmentedQuinticBezierCurve*, SpecSample>> samples = {
        {&fl0, {"fL0", 0.5, 0.098532489619, 3.432140338851}},
        {&fl0, {"fL0", 0.8, 0.870676613280, 0.868581694560}},
        {&fl0, {"fL0", 1.2, 0.823680970871, -1.387458761606}},
        {&fl0, {"fL0", 1.6, 0.263026883712, -1.402183877846}},
        {&fl1, {"fL0.1", 0.5, 0.117653354928, 1.727217805056}},
        {&fl1, {"fL0.1", 1.6, 0.263661676264, -1.386019886343}},
        {&fv, {"fV", -0.5, 0.158085604442, 0.642631454022}},
        {&fv, {"fV", -0.1, 0.625214284313, 2.298953258478}},
        {&fv, {"fV", 0.1, 1.225153837754, 0.684734392202}},
        {&fv, {"fV", 0.5, 1.331131569314, 0.163195514098}},
        {&fv_undamped, {"fV undamped", -0.5, 0.163722708966, 0.637716740726}},
        {&fv_undamped, {"fV undamped", 0.5, 1.327406178875, 0.162954278548}},
        {&fv_inv, {"fV inverse", 0.2, -0.447760763240, 1.330799990288}},
        {&fv_inv, {"fV inverse", 0.5, -0.169084471713, 0.652261067453}},
        {&fv_inv, {"fV inverse", 1.3, 0.343826678384, 5.149339583101}},
        {&fpe, {"fPE", 1.02, 0.000877438740, 0.120910126636}},
        {&fpe, {"fPE", 1.1, 0.017044835097, 0.227348359266}},
        {&fpe, {"fPE", 1.3, 0.126111183483, 1.070514371195}},
        {&fpe, {"fPE", 1.6, 0.717069527083, 2.762089944079}},
        {&fse, {"fSE", 1.01, 0.099678270122, 13.836036928206}},
        {&fse, {"fSE", 1.02, 0.260935982615, 19.584008318409}},
        {&fse, {"fSE", 1.03, 0.479398712348, 23.741602497374}},
    };
    for (const auto& [curve, s] : samples) {
        EXPECT_NEAR(curve->calcValue(s.x), s.y, kTol) << s.curve << " at " << s.x;
        EXPECT_NEAR(curve->calcDerivative(s.x, 1), s.dydx, kTol * std::max(1.0, std::abs(s.dydx)))
            << s.curve << " slope at " << s.x;
    }
}

TEST(CurveSpecSamples, ControlPointsOfTheDefaultTendonCurve) {
    // Computed by hand from docs/PHYSICS.md §3.7, 10 significant digits.
    const auto segments = TendonForceLengthCurve().getSegments();
    ASSERT_EQ(segments.size(), 2u);
    EXPECT_NEAR(segments[0].x[1], 1.001856061, 1e-9);
    EXPECT_NEAR(segments[0].x[3], 1.009094697, 1e-9);
    EXPECT_NEAR(segments[0].y[3], 0.08333333333, 1e-10);
    EXPECT_NEAR(segments[1].x[0], 1.014477273, 1e-9);
    EXPECT_NEAR(segments[1].x[5], 1.037121212, 1e-9);
    EXPECT_NEAR(segments[1].y[5], 2.0 / 3.0, 1e-15);
}

// ---- Shape properties over every curve ----------------------------------------------------------

class CurveProperties : public ::testing::TestWithParam<int> {
protected:
    std::shared_ptr<SegmentedQuinticBezierCurve> curve() const { return allCurves()[GetParam()]; }
    /// Points spanning the domain and a margin of extrapolation on both sides.
    static std::vector<double> grid(const SegmentedQuinticBezierCurve& c, int n) {
        const double width = c.getDomainEnd() - c.getDomainStart();
        std::vector<double> xs;
        for (int i = 0; i <= n; ++i) {
            xs.push_back(c.getDomainStart() - 0.1 * width + 1.2 * width * i / n);
        }
        return xs;
    }
    static std::vector<double> joints(const SegmentedQuinticBezierCurve& c) {
        std::vector<double> xs;
        for (const auto& s : c.getSegments()) {
            xs.push_back(s.x[0]);
        }
        xs.push_back(c.getDomainEnd());
        return xs;
    }
};

TEST_P(CurveProperties, IsMonotonicWhereTheModelSaysSo) {
    const auto c = curve();
    const bool active_force_length = c->getName() == "ActiveForceLengthCurve";
    double previous = c->calcValue(grid(*c, 20000).front());
    for (double x : grid(*c, 20000)) {
        const double y = c->calcValue(x);
        // Active force-length rises to its plateau at 1 and falls after; the others only rise.
        // 1e-15 and 1e-12: rounding of values O(1) and slopes O(10) on flat stretches.
        if (active_force_length && x > 1.0) {
            EXPECT_LE(y, previous + 1e-15) << c->getName() << " at " << x;
            EXPECT_LE(c->calcDerivative(x, 1), 1e-12) << c->getName() << " at " << x;
        } else {
            EXPECT_GE(y, previous - 1e-15) << c->getName() << " at " << x;
            EXPECT_GE(c->calcDerivative(x, 1), -1e-12) << c->getName() << " at " << x;
        }
        previous = y;
    }
}

TEST_P(CurveProperties, IsContinuouslyDifferentiableAtEveryJoint) {
    const auto c = curve();
    // Either side of a joint by h: value and slope differ by at most ~2h |y'| and ~2h |y''|;
    // with |y'| < 30 and |y''| < 1e4 on these curves, 1e-6 and 1e-4 bound that for h = 1e-9.
    constexpr double h = 1e-9;
    for (double x : joints(*c)) {
        const CurveValue left = c->calcValueAndDerivatives(x - h);
        const CurveValue right = c->calcValueAndDerivatives(x + h);
        EXPECT_NEAR(left.value, right.value, 1e-7) << c->getName() << " joint " << x;
        EXPECT_NEAR(left.first_derivative, right.first_derivative, 1e-5)
            << c->getName() << " joint " << x;
        // The construction makes curvature vanish at every joint (P1 = P2, P3 = P4).
        EXPECT_NEAR(c->calcDerivative(x, 2), 0.0,
                    1e-8 * std::max(1.0, std::abs(left.second_derivative) + 1.0))
            << c->getName() << " joint " << x;
    }
}

TEST_P(CurveProperties, DerivativesMatchCentralDifferences) {
    const auto c = curve();
    // h = 1e-6 (x units ~1). Truncation h^2 |y'''| / 6 and h^2 |y''''| / 6 peak on the tendon's toe
    // just above slack (|y''''| ~ 1e10 there: 0.19 off at h = 1e-5, measured), giving ~2e-3 on a
    // second derivative of ~200; rounding (u solved to 2e-14 in x) adds ~2e-5. Bounds relative to
    // max(1, |y''|): 1e-6 for the slope, 2e-4 for the curvature: room for both, yet far below a
    // wrong derivative. Points within 2h of a joint are skipped (the third derivative jumps).
    constexpr double h = 1e-6;
    const auto js = joints(*c);
    for (double x : grid(*c, 3001)) {
        bool near_joint = false;
        for (double j : js) {
            near_joint = near_joint || std::abs(x - j) < 2 * h;
        }
        if (near_joint) {
            continue;
        }
        const CurveValue v = c->calcValueAndDerivatives(x);
        const double fd1 = (c->calcValue(x + h) - c->calcValue(x - h)) / (2 * h);
        const double fd2 = (c->calcDerivative(x + h, 1) - c->calcDerivative(x - h, 1)) / (2 * h);
        EXPECT_NEAR(v.first_derivative, fd1, 1e-6 * std::max(1.0, std::abs(v.second_derivative)))
            << c->getName() << " at " << x;
        EXPECT_NEAR(v.second_derivative, fd2, 2e-4 * std::max(1.0, std::abs(v.second_derivative)))
            << c->getName() << " at " << x;
    }
}

TEST_P(CurveProperties, ExtrapolatesLinearlyOutsideTheDomain) {
    const auto c = curve();
    const auto& e = c->getExtrapolation();
    // Straight lines evaluated at x = x_a - d: only the rounding of x - x_a (1 ulp of x, times
    // slopes up to 13.3) separates the two, so 1e-14 relative to max(1, |y|).
    for (double d : {1e-3, 0.1, 2.0}) {
        const CurveValue below = c->calcValueAndDerivatives(c->getDomainStart() - d);
        const double expected_below = e.value_at_start - d * e.slope_at_start;
        EXPECT_NEAR(below.value, expected_below, 1e-14 * std::max(1.0, std::abs(expected_below)));
        EXPECT_EQ(below.first_derivative, e.slope_at_start);
        EXPECT_EQ(below.second_derivative, 0.0);
        const CurveValue above = c->calcValueAndDerivatives(c->getDomainEnd() + d);
        const double expected_above = e.value_at_end + d * e.slope_at_end;
        EXPECT_NEAR(above.value, expected_above, 1e-14 * std::max(1.0, std::abs(expected_above)));
        EXPECT_EQ(above.first_derivative, e.slope_at_end);
        EXPECT_EQ(above.second_derivative, 0.0);
    }
    // The extrapolation lines meet the curve: value and slope at the domain ends. The u-solve
    // stops at |X(u) - x| <= 2.2e-14 (OpenSim's tolerance), times slopes up to 13.3: 3e-13.
    EXPECT_NEAR(c->calcValue(c->getDomainStart()), e.value_at_start, 3e-13);
    EXPECT_NEAR(c->calcValue(c->getDomainEnd()), e.value_at_end, 3e-13);
    EXPECT_NEAR(c->calcDerivative(c->getDomainStart(), 1), e.slope_at_start, 1e-11);
    EXPECT_NEAR(c->calcDerivative(c->getDomainEnd(), 1), e.slope_at_end, 1e-11);
}

TEST_P(CurveProperties, NanGivesNan) {
    const auto c = curve();
    EXPECT_TRUE(std::isnan(c->calcValue(NAN)));
    EXPECT_TRUE(std::isnan(c->calcValueAndDerivatives(NAN).first_derivative));
}

INSTANTIATE_TEST_SUITE_P(EveryMillardCurve, CurveProperties,
                         ::testing::Range(0, static_cast<int>(allCurves().size())));

// ---- Energy integrals --------------------------------------------------------------------------

/// ∫_a^b y dx by composite 5-point Gauss-Legendre on n panels.
double gaussLegendre(const SegmentedQuinticBezierCurve& c, double a, double b, int n) {
    static const double nodes[5] = {0.0, -0.5384693101056831, 0.5384693101056831,
                                    -0.9061798459386640, 0.9061798459386640};
    static const double weights[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                      0.2369268850561891, 0.2369268850561891};
    double sum = 0.0;
    const double width = (b - a) / n;
    for (int i = 0; i < n; ++i) {
        const double mid = a + (i + 0.5) * width;
        for (int k = 0; k < 5; ++k) {
            sum += weights[k] * c.calcValue(mid + 0.5 * width * nodes[k]);
        }
    }
    return 0.5 * width * sum;
}

class CurveIntegral : public ::testing::TestWithParam<int> {
protected:
    std::shared_ptr<SegmentedQuinticBezierCurve> curve() const {
        if (GetParam() == 0) {
            return std::make_shared<FiberForceLengthCurve>();
        }
        return std::make_shared<TendonForceLengthCurve>();
    }
};

TEST_P(CurveIntegral, MatchesGaussLegendreQuadrature) {
    const auto c = curve();
    ASSERT_TRUE(c->hasIntegral());
    const double a = c->getDomainStart(), b = c->getDomainEnd();
    const double width = b - a;
    // Panels 1/4000 of the domain: the integrand is smooth except for jumps in its higher
    // derivatives at the joints, so quadrature is good to ~1e-14; 1e-12 absolute (the integrals
    // are O(0.01-1)) leaves room.
    for (double x : {a + 0.01 * width, a + 0.3 * width, a + 0.77 * width, b, b + 0.5 * width}) {
        const int panels = static_cast<int>(4000 * (x - a) / width) + 1;
        EXPECT_NEAR(c->calcIntegral(x), gaussLegendre(*c, a, x, panels), 1e-12)
            << c->getName() << " up to " << x;
    }
    // Zero at the domain start and below it (the curves are zero there).
    EXPECT_EQ(c->calcIntegral(a), 0.0);
    EXPECT_EQ(c->calcIntegral(a - 0.1), 0.0);
}

TEST_P(CurveIntegral, DerivativeOfTheIntegralIsTheCurve) {
    const auto c = curve();
    constexpr double h = 1e-6; // central difference of a C2 function: error ~h^2 |y''| ~ 1e-8
    for (double t = -0.05; t <= 1.2; t += 0.05) {
        const double x = c->getDomainStart() + t * (c->getDomainEnd() - c->getDomainStart());
        const double fd = (c->calcIntegral(x + h) - c->calcIntegral(x - h)) / (2 * h);
        EXPECT_NEAR(fd, c->calcValue(x), 1e-7) << c->getName() << " at " << x;
    }
}

INSTANTIATE_TEST_SUITE_P(PassiveAndTendon, CurveIntegral, ::testing::Values(0, 1));

TEST(CurveIntegral, IsUnavailableOnCurvesWithoutOne) {
    const ActiveForceLengthCurve fl;
    EXPECT_FALSE(fl.hasIntegral());
    try {
        (void)fl.calcIntegral(1.0);
        FAIL() << "expected std::logic_error";
    } catch (const std::logic_error& e) {
        EXPECT_STREQ(e.what(), "ActiveForceLengthCurve: this curve was built without its integral");
    }
}

} // namespace
} // namespace musclesim
