// Excitation sources: OpenSim's StepFunction against its closed form (docs/PHYSICS.md §9), its
// validation messages, and the reversed step OpenSim accepts (with musclesim's warning).

#include "musclesim/physics/Excitation.h"
#include "musclesim/base/ParameterError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace musclesim {
namespace {

/// S(ξ) = 10ξ³ − 15ξ⁴ + 6ξ⁵, written out independently of the implementation.
double smoothStep(double xi) {
    return 10 * std::pow(xi, 3) - 15 * std::pow(xi, 4) + 6 * std::pow(xi, 5);
}

TEST(StepExcitation, MatchesTheQuinticSmoothStepAndItsDerivative) {
    const StepExcitation step({0.5, 3.0, 0.3, 1.0});
    EXPECT_EQ(step.calcValue(0.0), 0.3);
    EXPECT_EQ(step.calcValue(0.5), 0.3);
    EXPECT_EQ(step.calcValue(3.0), 1.0);
    EXPECT_EQ(step.calcValue(7.0), 1.0);
    for (double t = 0.55; t < 3.0; t += 0.25) {
        const double xi = (t - 0.5) / 2.5;
        // Rounding only: the expanded form's terms reach 10 near ξ = 1, so ~1e-15 per term.
        EXPECT_NEAR(step.calcValue(t), 0.3 + 0.7 * smoothStep(xi), 1e-14) << "t = " << t;
        const double slope = 0.7 / 2.5 * 30 * xi * xi * (xi - 1) * (xi - 1);
        EXPECT_NEAR(step.calcDerivative(t), slope, 1e-14) << "t = " << t;
    }
    // Halfway the smooth step is exactly halfway.
    EXPECT_NEAR(step.calcValue(1.75), 0.65, 1e-15);
}

TEST(StepExcitation, EqualOrNonFiniteTimesAndValuesAreRefusedNamingTheField) {
    auto message = [](const StepExcitation::Parameters& p) {
        try {
            StepExcitation step(p);
        } catch (const InvalidParameterError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message({0.5, 0.5, 0, 1}).find("transition_end_time"), std::string::npos);
    EXPECT_NE(message({0.5, 0.5, 0, 1}).find("different from transition_start_time = 0.5"),
              std::string::npos)
        << message({0.5, 0.5, 0, 1});
    EXPECT_NE(message({NAN, 1, 0, 1}).find("transition_start_time"), std::string::npos);
    EXPECT_NE(message({0, INFINITY, 0, 1}).find("transition_end_time"), std::string::npos);
    EXPECT_NE(message({0, 1, NAN, 1}).find("start_value"), std::string::npos);
    EXPECT_NE(message({0, 1, 0, INFINITY}).find("end_value"), std::string::npos);
}

TEST(StepExcitation, AReversedStepIsOpenSimsAndIsWarnedAbout) {
    const StepExcitation reversed({3.0, 0.5, 0.3, 1.0});
    const StepExcitation forward({0.5, 3.0, 1.0, 0.3});
    EXPECT_TRUE(forward.getWarnings().empty());
    const std::vector<std::string> warnings = reversed.getWarnings();
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("transition_end_time 0.5 s is before transition_start_time 3 s"),
              std::string::npos)
        << warnings[0];
    // OpenSim's semantics: end_value until t1, start_value from t0, the same smooth step between:
    // exactly the forward step with the values swapped.
    for (double t = 0.0; t <= 4.0; t += 0.125) {
        EXPECT_NEAR(reversed.calcValue(t), forward.calcValue(t), 1e-15) << "t = " << t;
    }
}

} // namespace
} // namespace musclesim
