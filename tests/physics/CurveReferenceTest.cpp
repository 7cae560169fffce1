// The Millard curves against OpenSim 4.5.2's own tables (data/curves/), every grid point, all three
// parameter sets: as constructed, as the damped muscle resolves them, as the undamped one does.

#include "support/CsvTable.h"

#include "musclesim/physics/curves/ActiveForceLengthCurve.h"
#include "musclesim/physics/curves/FiberForceLengthCurve.h"
#include "musclesim/physics/curves/ForceVelocityInverseCurve.h"
#include "musclesim/physics/curves/TendonForceLengthCurve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>

namespace musclesim {
namespace {

// Promised: 1e-9 / 1e-7 / 1e-5. Reached (max over every grid point of all 15 tables, printed
// by this test): value 4.9e-13, first derivative 5.1e-11, second derivative 1.2e-7, all three worst
// on the tendon curve's toe just above slack, where its second derivative is ~5e3 and changes fast:
// OpenSim stops its u-solve at |X(u) - x| <= 2.2e-14, and that x error times the steep slope (and
// curvature change) is the whole difference. Tolerances are ~10x the worst measured error.
constexpr double kValueTolerance = 5e-12;             // issue asks 1e-9
constexpr double kFirstDerivativeTolerance = 5e-10;   // issue asks 1e-7
constexpr double kSecondDerivativeTolerance = 1.5e-6; // issue asks 1e-5

struct CurveCase {
    std::string set;  // folder under data/curves
    std::string file; // table name
    std::function<std::shared_ptr<SegmentedQuinticBezierCurve>()> make;
};

std::ostream& operator<<(std::ostream& out, const CurveCase& c) {
    return out << c.set << "/" << c.file;
}

ActiveForceLengthParameters activeForceLengthWithFloor(double minimum_value) {
    ActiveForceLengthParameters p;
    p.minimum_value = minimum_value;
    return p;
}

// The undamped elastic muscle raises the force-velocity end slopes to half the near-vmax slopes.
ForceVelocityParameters undampedForceVelocity() {
    ForceVelocityParameters p;
    p.concentric_slope_at_vmax = 0.5 * p.concentric_slope_near_vmax;
    p.eccentric_slope_at_vmax = 0.5 * p.eccentric_slope_near_vmax;
    return p;
}

template <class Curve, class... Args> auto maker(Args... args) {
    return [=]() { return std::make_shared<Curve>(args...); };
}

std::vector<CurveCase> allCases() {
    const auto muscle_inverse = ForceVelocityInverseCurve::forMuscle(ForceVelocityParameters{});
    std::vector<CurveCase> cases;
    for (const std::string set :
         {"default_constructed", "finalized_damped", "finalized_undamped"}) {
        const bool damped = set == "finalized_damped";
        const bool undamped = set == "finalized_undamped";
        cases.push_back(
            {set, "active_force_length",
             maker<ActiveForceLengthCurve>(activeForceLengthWithFloor(damped ? 0.0 : 0.1))});
        cases.push_back({set, "force_velocity",
                         undamped ? maker<ForceVelocityCurve>(undampedForceVelocity())
                                  : maker<ForceVelocityCurve>(ForceVelocityParameters{})});
        cases.push_back(
            {set, "force_velocity_inverse",
             set == "default_constructed"
                 ? maker<ForceVelocityInverseCurve>(ForceVelocityInverseCurve::defaultParameters())
                 : maker<ForceVelocityInverseCurve>(muscle_inverse)});
        cases.push_back({set, "fiber_force_length",
                         maker<FiberForceLengthCurve>(FiberForceLengthParameters{})});
        cases.push_back({set, "tendon_force_length",
                         maker<TendonForceLengthCurve>(TendonForceLengthParameters{})});
    }
    return cases;
}

class CurveReferenceTest : public ::testing::TestWithParam<CurveCase> {};

TEST_P(CurveReferenceTest, MatchesOpenSimAtEveryGridPoint) {
    const CurveCase& c = GetParam();
    const auto table =
        test::CsvTable::read(test::dataPath("curves/" + c.set + "/" + c.file + ".csv"));
    const auto curve = c.make();
    ASSERT_GT(table.getNumRows(), 1000u);

    double worst_value = 0, worst_first = 0, worst_second = 0;
    for (std::size_t i = 0; i < table.getNumRows(); ++i) {
        const auto& row = table.getRow(i);
        const double x = row[0];
        const CurveValue v = curve->calcValueAndDerivatives(x);
        EXPECT_NEAR(v.value, row[1], kValueTolerance) << "x = " << x;
        EXPECT_NEAR(v.first_derivative, row[2], kFirstDerivativeTolerance) << "x = " << x;
        EXPECT_NEAR(v.second_derivative, row[3], kSecondDerivativeTolerance) << "x = " << x;
        // The single-quantity entry points give the same numbers.
        EXPECT_EQ(curve->calcValue(x), v.value);
        EXPECT_EQ(curve->calcDerivative(x, 1), v.first_derivative);
        worst_value = std::max(worst_value, std::abs(v.value - row[1]));
        worst_first = std::max(worst_first, std::abs(v.first_derivative - row[2]));
        worst_second = std::max(worst_second, std::abs(v.second_derivative - row[3]));
    }
    std::cout << "[ measured ] " << c << ": max |error| value " << worst_value << ", d1 "
              << worst_first << ", d2 " << worst_second << "\n";
}

INSTANTIATE_TEST_SUITE_P(OpenSim452, CurveReferenceTest, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<CurveCase>& param_info) {
                             return param_info.param.set + "_" + param_info.param.file;
                         });

} // namespace
} // namespace musclesim
