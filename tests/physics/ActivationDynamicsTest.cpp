// First-order activation dynamics: OpenSim 4.5.2's derivative table, steady states, bounds through
// step responses, and rise and fall times against their closed-form values, for each formulation.

#include "support/CsvTable.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/ActivationDynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace musclesim {
namespace {

constexpr double kTauA_s = 0.010;
constexpr double kTauD_s = 0.040;
constexpr double kMinActivation = 0.01;

ActivationDynamics makeModel(ActivationFormulation formulation) {
    ActivationParameters p;
    p.formulation = formulation;
    return ActivationDynamics(p);
}

// ---- OpenSim's own numbers ---------------------------------------------------------------------

TEST(ActivationDynamicsReference, MatchesOpenSimDerivativeOnEveryGridPoint) {
    const auto table = test::CsvTable::read(test::dataPath("activation_derivative.csv"));
    ASSERT_EQ(table.getNumRows(), 676u); // the 26 x 26 grid
    const ActivationDynamics model;      // OpenSim45 with OpenSim's defaults
    int zeros = 0;
    for (std::size_t i = 0; i < table.getNumRows(); ++i) {
        const auto& row = table.getRow(i);
        const double a = row[0], u = row[1], expected = row[2];
        const double actual = model.calcDerivative(a, u);
        if (expected == 0.0) {
            ++zeros;
            // Same operations as OpenSim: an exact zero should come out as zero (1e-15 allowed).
            EXPECT_NEAR(actual, 0.0, 1e-15) << "a = " << a << ", u = " << u;
        } else {
            // 1e-12 relative: a few ulps of a handful of operations.
            EXPECT_NEAR(actual, expected, 1e-12 * std::abs(expected))
                << "a = " << a << ", u = " << u;
        }
    }
    EXPECT_GT(zeros, 0); // the grid includes points where excitation equals clamped activation
}

TEST(ActivationDynamicsReference, UsesRawExcitationAndClampedActivation) {
    const ActivationDynamics model;
    // Activation state above 1 is used as 1: u = 1 gives no change.
    EXPECT_EQ(model.calcDerivative(1.2, 1.0), 0.0);
    // Excitation above 1 is not clamped: it keeps driving the state up, with τ at ā = 1.
    EXPECT_DOUBLE_EQ(model.calcDerivative(1.0, 1.5), 0.5 / (kTauA_s * 2.0));
    // Below a_min with zero excitation the used activation is a_min and the state drifts down.
    EXPECT_DOUBLE_EQ(model.calcDerivative(0.0, 0.0),
                     -kMinActivation * (0.5 + 1.5 * kMinActivation) / kTauD_s);
    EXPECT_EQ(model.clampActivation(-0.3), kMinActivation);
    EXPECT_EQ(model.clampActivation(1.7), 1.0);
    EXPECT_EQ(model.clampActivation(0.4), 0.4);
}

TEST(ActivationDynamicsReference, EqualExcitationAndActivationUsesDeactivationBranch) {
    const ActivationDynamics model;
    const double a = 0.3;
    EXPECT_DOUBLE_EQ(model.calcTimeConstant(a, a), kTauD_s / (0.5 + 1.5 * a));
    EXPECT_DOUBLE_EQ(model.calcTimeConstant(a, a + 1e-9), kTauA_s * (0.5 + 1.5 * a));
}

// ---- Variants ----------------------------------------------------------------------------------

TEST(ActivationDynamicsVariants, ClampedExcitationClampsBoth) {
    const auto model = makeModel(ActivationFormulation::ClampedExcitation);
    // u = 0 is used as a_min: at ā = a_min nothing changes (OpenSim45 would drift below).
    EXPECT_EQ(model.calcDerivative(kMinActivation, 0.0), 0.0);
    EXPECT_EQ(model.calcDerivative(0.0, 0.0), 0.0);
    // u = 1.5 is used as 1: at ā = 1 nothing changes.
    EXPECT_EQ(model.calcDerivative(1.0, 1.5), 0.0);
    const double a = 0.5;
    EXPECT_DOUBLE_EQ(model.calcDerivative(a, 0.0),
                     (kMinActivation - a) * (0.5 + 1.5 * a) / kTauD_s);
}

TEST(ActivationDynamicsVariants, NormalizedActivationUsesNormalizedErrorAndTimeConstant) {
    const auto model = makeModel(ActivationFormulation::NormalizedActivation);
    const double a = 0.4;
    const double a_hat = (a - kMinActivation) / (1 - kMinActivation);
    EXPECT_DOUBLE_EQ(model.calcDerivative(a, 1.0), (1.0 - a_hat) / (kTauA_s * (0.5 + 1.5 * a_hat)));
    EXPECT_DOUBLE_EQ(model.calcDerivative(a, 0.0), -a_hat * (0.5 + 1.5 * a_hat) / kTauD_s);
    // Zero excitation is at rest at a_min; full excitation at 1.
    EXPECT_EQ(model.calcDerivative(kMinActivation, 0.0), 0.0);
    EXPECT_EQ(model.calcDerivative(1.0, 1.0), 0.0);
}

struct SteadyStateCase {
    ActivationFormulation formulation;
    double excitation;
    double expected;
};

class ActivationSteadyState : public ::testing::TestWithParam<SteadyStateCase> {};

TEST_P(ActivationSteadyState, DerivativeVanishesAtTheSteadyState) {
    const auto c = GetParam();
    const auto model = makeModel(c.formulation);
    const double a_ss = model.calcSteadyStateActivation(c.excitation);
    EXPECT_DOUBLE_EQ(a_ss, c.expected);
    // At the steady state the derivative is zero (to rounding of the normalization).
    EXPECT_NEAR(model.calcDerivative(a_ss, c.excitation), 0.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    AllFormulations, ActivationSteadyState,
    ::testing::Values(
        SteadyStateCase{ActivationFormulation::OpenSim45, 0.3, 0.3},
        SteadyStateCase{ActivationFormulation::OpenSim45, 1.0, 1.0},
        SteadyStateCase{ActivationFormulation::OpenSim45, kMinActivation, kMinActivation},
        SteadyStateCase{ActivationFormulation::ClampedExcitation, 0.3, 0.3},
        SteadyStateCase{ActivationFormulation::ClampedExcitation, 0.0, kMinActivation},
        SteadyStateCase{ActivationFormulation::ClampedExcitation, 1.4, 1.0},
        SteadyStateCase{ActivationFormulation::NormalizedActivation, 0.0, kMinActivation},
        SteadyStateCase{ActivationFormulation::NormalizedActivation, 0.5,
                        kMinActivation + 0.5 * (1 - kMinActivation)},
        SteadyStateCase{ActivationFormulation::NormalizedActivation, 1.0, 1.0}));

// ---- Step responses ----------------------------------------------------------------------------

/// Integrates da/dt = f(a, u(t)) with classical RK4 at a fixed step and reports every step.
void integrate(const ActivationDynamics& model, double a0, const std::function<double(double)>& u,
               double t_end_s, double dt_s, const std::function<void(double, double)>& observe) {
    double a = a0;
    const int steps = static_cast<int>(std::lround(t_end_s / dt_s));
    observe(0.0, a);
    for (int i = 0; i < steps; ++i) {
        const double t = i * dt_s;
        const double k1 = model.calcDerivative(a, u(t));
        const double k2 = model.calcDerivative(a + 0.5 * dt_s * k1, u(t + 0.5 * dt_s));
        const double k3 = model.calcDerivative(a + 0.5 * dt_s * k2, u(t + 0.5 * dt_s));
        const double k4 = model.calcDerivative(a + dt_s * k3, u(t + dt_s));
        a += dt_s / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
        observe(t + dt_s, a);
    }
}

/// Time [s] at which a constant-excitation response from a0 first crosses `level`, linearly
/// interpolated between RK4 steps.
double crossingTime(const ActivationDynamics& model, double a0, double excitation, double level,
                    double t_end_s) {
    constexpr double kStep_s = 1e-6;
    double previous_t = 0, previous_a = a0, crossing = NAN;
    integrate(
        model, a0, [=](double) { return excitation; }, t_end_s, kStep_s,
        [&](double t, double a) {
            if (std::isnan(crossing) && (a - level) * (previous_a - level) <= 0 && t > 0) {
                crossing = previous_t + (level - previous_a) / (a - previous_a) * kStep_s;
            }
            previous_t = t;
            previous_a = a;
        });
    return crossing;
}

// Closed forms (c0 = 0.5, c1 = 1.5) in the variable x that τ uses, from separating variables:
//   rise to u = 1:  t(x) = τ_a [(c0 + c1) ln((1 - x0)/(1 - x)) - c1 (x - x0)]
//   fall to u = uf: t(x) = τ_d / (c0 + c1 uf) [ln((x0 - uf)/(x - uf)) - ln((c0 + c1 x0)/(c0 + c1
//   x))]
double analyticRiseTime(double x0, double x, double tau_s) {
    return tau_s * (2.0 * std::log((1 - x0) / (1 - x)) - 1.5 * (x - x0));
}
double analyticFallTime(double x0, double x, double uf, double tau_s) {
    return tau_s / (0.5 + 1.5 * uf) *
           (std::log((x0 - uf) / (x - uf)) - std::log((0.5 + 1.5 * x0) / (0.5 + 1.5 * x)));
}

// RK4 at 1 us steps on a response lasting ~10 ms, with linear interpolation of the crossing:
// the crossing time is good to ~1e-12 s; 1e-9 s leaves room and still catches a 0.1% error in τ.
constexpr double kCrossingTolerance_s = 1e-9;

TEST(ActivationStepResponse, RiseAndFallTimesMatchClosedFormOpenSim45) {
    const ActivationDynamics model;
    // 10% -> 90% of the way from a_min to 1.
    const double low = kMinActivation + 0.1 * (1 - kMinActivation);
    const double high = kMinActivation + 0.9 * (1 - kMinActivation);
    const double rise_s = crossingTime(model, low, 1.0, high, 0.2);
    EXPECT_NEAR(rise_s, analyticRiseTime(low, high, kTauA_s), kCrossingTolerance_s);
    // Falling to the minimum excitation from high to low.
    const double fall_s = crossingTime(model, high, kMinActivation, low, 0.5);
    EXPECT_NEAR(fall_s, analyticFallTime(high, low, kMinActivation, kTauD_s), kCrossingTolerance_s);
    // Deactivation is slower than activation (τ_d = 4 τ_a, partly offset by τ's dependence on ā).
    EXPECT_GT(fall_s, 2 * rise_s);
    std::cout << "[ measured ] OpenSim45 10-90% rise " << rise_s * 1e3 << " ms, 90-10% fall "
              << fall_s * 1e3 << " ms\n";
}

TEST(ActivationStepResponse, RiseAndFallTimesMatchClosedFormClampedExcitation) {
    const auto model = makeModel(ActivationFormulation::ClampedExcitation);
    const double low = 0.2, high = 0.8;
    EXPECT_NEAR(crossingTime(model, low, 3.0, high, 0.2), analyticRiseTime(low, high, kTauA_s),
                kCrossingTolerance_s); // excitation 3 is used as 1
    EXPECT_NEAR(crossingTime(model, high, -1.0, low, 0.5),
                analyticFallTime(high, low, kMinActivation, kTauD_s),
                kCrossingTolerance_s); // excitation -1 is used as a_min
}

TEST(ActivationStepResponse, RiseAndFallTimesMatchClosedFormNormalizedActivation) {
    const auto model = makeModel(ActivationFormulation::NormalizedActivation);
    // In â the ODE is the OpenSim45 one with time constants scaled by (1 - a_min).
    const double scale = 1 - kMinActivation;
    const double hat_low = 0.1, hat_high = 0.9;
    const double low = kMinActivation + hat_low * scale, high = kMinActivation + hat_high * scale;
    EXPECT_NEAR(crossingTime(model, low, 1.0, high, 0.2),
                analyticRiseTime(hat_low, hat_high, scale * kTauA_s), kCrossingTolerance_s);
    EXPECT_NEAR(crossingTime(model, high, 0.0, low, 0.5),
                analyticFallTime(hat_high, hat_low, 0.0, scale * kTauD_s), kCrossingTolerance_s);
}

TEST(ActivationStepResponse, ConstantTimeConstantCoefficientsGiveAnExponential) {
    // c0 = 1, c1 = 0 makes τ = τ_a constant: a(t) = 1 - (1 - a0) exp(-t / τ_a).
    ActivationParameters p;
    p.time_constant_offset = 1.0;
    p.time_constant_slope = 0.0;
    const ActivationDynamics model(p);
    const double a0 = 0.05, level = 0.9;
    EXPECT_NEAR(crossingTime(model, a0, 1.0, level, 0.2),
                kTauA_s * std::log((1 - a0) / (1 - level)), kCrossingTolerance_s);
}

struct BoundsCase {
    ActivationFormulation formulation;
    double low_excitation;
};

class ActivationBounds : public ::testing::TestWithParam<BoundsCase> {};

TEST_P(ActivationBounds, StateStaysInMinimumToOneThroughSteps) {
    const auto [formulation, low_u] = GetParam();
    const auto model = makeModel(formulation);
    // Excitation: low, a full step up at 0.1 s, back down at 0.4 s, a half step at 0.7 s.
    auto excitation = [low = low_u](double t) {
        return t < 0.1 ? low : t < 0.4 ? 1.0 : t < 0.7 ? low : 0.5;
    };
    double lowest = 1, highest = 0;
    integrate(model, kMinActivation, excitation, 1.0, 1e-5, [&](double, double a) {
        lowest = std::min(lowest, a);
        highest = std::max(highest, a);
    });
    EXPECT_GE(lowest, kMinActivation);
    EXPECT_LE(highest, 1.0);
    // It actually got near full activation, so the bound was tested.
    EXPECT_GT(highest, 0.99);
}

INSTANTIATE_TEST_SUITE_P(
    AllFormulations, ActivationBounds,
    ::testing::Values(BoundsCase{ActivationFormulation::OpenSim45, kMinActivation},
                      BoundsCase{ActivationFormulation::ClampedExcitation, 0.0},
                      BoundsCase{ActivationFormulation::ClampedExcitation, -0.5},
                      BoundsCase{ActivationFormulation::NormalizedActivation, 0.0}));

TEST(ActivationBounds,
     OpenSim45StateDriftsBelowMinimumWithZeroExcitationWhileUsedActivationIsBounded) {
    const ActivationDynamics model;
    double final_a = 0;
    integrate(
        model, kMinActivation, [](double) { return 0.0; }, 0.5, 1e-4,
        [&](double, double a) { final_a = a; });
    // ā stays a_min, so da/dt is the constant -a_min (0.5 + 1.5 a_min) / τ_d: a linear drift.
    const double drift_per_s = kMinActivation * (0.5 + 1.5 * kMinActivation) / kTauD_s;
    EXPECT_NEAR(final_a, kMinActivation - 0.5 * drift_per_s, 1e-12);
    EXPECT_EQ(model.clampActivation(final_a), kMinActivation);
}

// ---- Parameter validation ----------------------------------------------------------------------

void expectInvalid(const ActivationParameters& p, const std::string& message) {
    try {
        ActivationDynamics model(p);
        FAIL() << "expected InvalidParameterError: " << message;
    } catch (const InvalidParameterError& e) {
        EXPECT_EQ(std::string(e.what()), message);
    }
}

TEST(ActivationParameterValidation, RejectsOutOfRangeValuesWithActionableMessages) {
    ActivationParameters p;
    p.activation_time_constant_s = 0.0;
    expectInvalid(p, "ActivationDynamics: activation_time_constant = 0 is out of range; allowed: "
                     "activation_time_constant > 0 s (at least 2e-14 s)");
    p = {};
    p.deactivation_time_constant_s = -0.04;
    expectInvalid(p, "ActivationDynamics: deactivation_time_constant = -0.04 is out of range; "
                     "allowed: deactivation_time_constant > 0 s (at least 2e-14 s)");
    p = {};
    p.minimum_activation = 1.0;
    expectInvalid(p, "ActivationDynamics: minimum_activation = 1 is out of range; allowed: 0 <= "
                     "minimum_activation < 1");
    p = {};
    p.minimum_activation = -0.01;
    expectInvalid(p, "ActivationDynamics: minimum_activation = -0.01 is out of range; allowed: 0 "
                     "<= minimum_activation < 1");
    p = {};
    p.minimum_activation = NAN;
    expectInvalid(p, "ActivationDynamics: minimum_activation = nan is out of range; allowed: 0 <= "
                     "minimum_activation < 1");
    p = {};
    p.time_constant_offset = 0.0;
    expectInvalid(p, "ActivationDynamics: time_constant_offset = 0 is out of range; allowed: "
                     "time_constant_offset > 0 (Thelen 2003: 0.5)");
    p = {};
    p.time_constant_slope = -0.6;
    expectInvalid(p, "ActivationDynamics: time_constant_slope = -0.6 is out of range; allowed: "
                     "time_constant_slope > -time_constant_offset = -0.5 (Thelen 2003: 1.5)");
}

TEST(ActivationParameterValidation, AcceptsZeroMinimumActivation) {
    // The damped and rigid-tendon muscles allow a_min = 0 (docs/PHYSICS.md §1.2).
    ActivationParameters p;
    p.minimum_activation = 0.0;
    const ActivationDynamics model(p);
    EXPECT_DOUBLE_EQ(model.calcDerivative(0.0, 1.0), 1.0 / (kTauA_s * 0.5));
}

TEST(ActivationFormulationNames, AreStable) {
    EXPECT_STREQ(toString(ActivationFormulation::OpenSim45), "opensim45");
    EXPECT_STREQ(toString(ActivationFormulation::ClampedExcitation), "clamped_excitation");
    EXPECT_STREQ(toString(ActivationFormulation::NormalizedActivation), "normalized_activation");
}

} // namespace
} // namespace musclesim
