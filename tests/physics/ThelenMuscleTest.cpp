// Thelen2003Muscle's evaluation chain and initial equilibrium against values computed
// independently from OpenSim 4.5.2's equations (a separate re-implementation in IEEE doubles),
// and its own consistency: stiffnesses against finite differences of its forces, the potential
// energy's derivative against the forces, the equilibrium's residual.

#include "support/Arm26Muscles.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/thelen/ThelenMuscle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace musclesim {
namespace {

using test::arm26Muscle;

/// Relative agreement of a value with an independent double evaluation of the same closed form
/// (relative to 1 for values below 1): measured equal to the last bit; 1e-14 leaves room for
/// another C library's last bits of exp, asin and tan.
void expectRelativeNear(double actual, double expected, double relative, const char* what) {
    EXPECT_NEAR(actual, expected, relative * std::max(1.0, std::abs(expected))) << what;
}
constexpr double kClosedForm = 1e-14;

TEST(ThelenMuscleOutputs, NonPennatedBicepsMatchesTheIndependentEvaluation) {
    const ThelenMuscle biceps = arm26Muscle("BIClong");
    const MuscleOutputs out = biceps.calcOutputs({0.3, 0.11, 0.39, 0.05});
    expectRelativeNear(out.active_force_length_multiplier, 0.9951576146087905, kClosedForm, "fal");
    expectRelativeNear(out.tendon_force_multiplier, 0.7550277802048936, kClosedForm, "fse");
    expectRelativeNear(out.force_velocity_multiplier, 2.529005687545301, kClosedForm, "fv");
    expectRelativeNear(out.normalized_fiber_velocity, 3.892588732389913, kClosedForm, "dlceN");
    expectRelativeNear(out.fiber_velocity_mps, 4.50372516337513, kClosedForm, "dl");
    expectRelativeNear(out.tendon_velocity_mps, -4.45372516337513, kClosedForm, "dtl");
    expectRelativeNear(out.tendon_force_N, 471.36384318191506, kClosedForm, "tension");
    expectRelativeNear(out.fiber_force_N, 471.36384318191506, kClosedForm, "fiber force");
    EXPECT_FALSE(out.clamped);
    expectRelativeNear(biceps.calcActivationDerivative(0.3, 0.2), -2.374999999999999, kClosedForm,
                       "da/dt");
}

TEST(ThelenMuscleOutputs, PennatedTricepsWithASlackTendonMatchesTheIndependentEvaluation) {
    const ThelenMuscle triceps = arm26Muscle("TRIlong");
    const MuscleOutputs out = triceps.calcOutputs({0.5, 0.14, 0.28, -0.1});
    expectRelativeNear(out.pennation_angle_rad, 0.2003386200157227, kClosedForm, "phi");
    expectRelativeNear(out.tendon_length_m, 0.14280010524616607, kClosedForm, "tl");
    expectRelativeNear(out.passive_force_multiplier, 0.0064898806300847265, kClosedForm, "fpe");
    EXPECT_EQ(out.tendon_force_multiplier, 0.0); // the tendon is shorter than its slack length
    expectRelativeNear(out.force_velocity_multiplier, -0.013031912016645312, kClosedForm, "fv");
    expectRelativeNear(out.normalized_fiber_velocity, -0.6602947617117477, kClosedForm, "dlceN");
    expectRelativeNear(out.fiber_velocity_mps, -0.8847949806937421, kClosedForm, "dl");
    expectRelativeNear(out.tendon_velocity_mps, 0.8028527136946831, kClosedForm, "dtl");
    // The algebraic f_V carries the passive force the slack tendon cannot: a negative active
    // force, and a fiber force that cancels to ~0.
    expectRelativeNear(out.active_fiber_force_N, -5.182299480735256, kClosedForm, "active");
    expectRelativeNear(out.passive_fiber_force_N, 5.182299480735256, kClosedForm, "passive");
    EXPECT_NEAR(out.fiber_force_N, 0.0, 1e-12);
    EXPECT_EQ(out.tendon_force_N, 0.0);
    expectRelativeNear(triceps.calcActivationDerivative(0.5, 0.6), 7.999999999999998, kClosedForm,
                       "da/dt");
}

TEST(ThelenMuscleOutputs, AClampedFiberStopsAndCarriesNoFiberForce) {
    // A pennated fiber state below its minimum length, fully active, its tendon stretched
    // 0.5 %: the tendon's pull along the fiber (f_SE / cos φ_max = 0.19) is less than the
    // isometric active force there (f_L(0.21) = 0.29), so the fiber would shorten. OpenSim
    // clamps it.
    const ThelenMuscle triceps = arm26Muscle("TRIlong");
    const double lmin = triceps.getMinimumFiberLength();
    EXPECT_NEAR(lmin, 0.028000520910322107, 1e-17);
    const double tsl = triceps.getParameters().tendon_slack_length;
    const double path_m = 0.1 * lmin + 1.005 * tsl; // cos φ_max = 0.1
    const MuscleOutputs out = triceps.calcOutputs({1.0, 0.5 * lmin, path_m, -0.3});
    ASSERT_TRUE(out.clamped);
    EXPECT_EQ(out.fiber_length_m, lmin);
    EXPECT_EQ(out.fiber_velocity_mps, 0.0);
    EXPECT_EQ(out.force_velocity_multiplier, 1.0);
    EXPECT_EQ(out.fiber_force_N, 0.0);
    EXPECT_EQ(out.tendon_velocity_mps, -0.3); // the path's speed, all in the tendon
    EXPECT_GT(out.tendon_force_N, 0.0);       // the tendon still pulls
    // Stretched 5 %, the tendon pulls the fiber longer: the same state is not clamped (the
    // test reads the velocity too).
    EXPECT_FALSE(triceps.calcOutputs({1.0, 0.5 * lmin, 0.1 * lmin + 1.05 * tsl, -0.3}).clamped);
}

TEST(ThelenMuscleOutputs, StiffnessesAreTheDerivativesOfTheForces) {
    for (const char* name : {"TRIlong", "BIClong"}) {
        const ThelenMuscle muscle = arm26Muscle(name);
        const double ofl = muscle.getParameters().optimal_fiber_length;
        const double tsl = muscle.getParameters().tendon_slack_length;
        const double fiso = muscle.getParameters().max_isometric_force;
        const double a = 0.6;
        const double l = 1.1 * ofl;
        const MuscleOutputs out = muscle.calcOutputs({a, l, l + 1.02 * tsl, 0.0});
        // The fiber force at fixed f_V as the fiber length changes, by central differences
        // (step 1e-7 m: truncation ~1e-14 relative, rounding ~1e-9 relative).
        const double h = 1e-7;
        const auto fiber_force = [&](double length) {
            const ThelenActiveForceLengthCurve& fal = muscle.getActiveForceLengthCurve();
            const ThelenFiberForceLengthCurve& fpe = muscle.getFiberForceLengthCurve();
            return (a * fal.calcValue(length / ofl) * out.force_velocity_multiplier +
                    fpe.calcValue(length / ofl)) *
                   fiso;
        };
        const double fiber_fd = (fiber_force(l + h) - fiber_force(l - h)) / (2 * h);
        EXPECT_NEAR(out.fiber_stiffness_Npm, fiber_fd, 1e-6 * std::abs(fiber_fd)) << name;
        const ThelenTendonForceLengthCurve& fse = muscle.getTendonForceLengthCurve();
        const double tl = out.tendon_length_m;
        const double tendon_fd =
            (fse.calcValue((tl + h) / tsl) - fse.calcValue((tl - h) / tsl)) * fiso / (2 * h);
        EXPECT_NEAR(out.tendon_stiffness_Npm, tendon_fd, 1e-6 * tendon_fd) << name;
        const double kf = out.fiber_stiffness_along_tendon_Npm;
        const double kt = out.tendon_stiffness_Npm;
        EXPECT_NEAR(out.muscle_stiffness_Npm, kf * kt / (kf + kt), 1e-12 * kt) << name;
    }
}

TEST(ThelenMuscleEnergy, PotentialEnergyChangesAtTheRateTheElasticForcesDoWork) {
    // d(PE)/dL at a fixed fiber is the tendon force; d(PE)/dl at a fixed tendon length is
    // the passive force along the tendon minus the tendon force's share.
    for (const char* name : {"TRIlat", "BICshort"}) {
        const ThelenMuscle muscle = arm26Muscle(name);
        const double ofl = muscle.getParameters().optimal_fiber_length;
        const double tsl = muscle.getParameters().tendon_slack_length;
        for (const double strain : {0.01, 0.03}) { // in the toe and on the line
            const double l = 1.3 * ofl;
            const double cos_phi = std::cos(muscle.getPennation().calcPennationAngle(l));
            const double L = l * cos_phi + (1.0 + strain) * tsl;
            const double h = 1e-7;
            const double dPE_dL =
                (muscle.calcPotentialEnergy(l, L + h) - muscle.calcPotentialEnergy(l, L - h)) /
                (2 * h);
            const MuscleOutputs out = muscle.calcOutputs({0.01, l, L, 0.0});
            // Central differences of step 1e-7 m: ~1e-7 relative at these forces.
            EXPECT_NEAR(dPE_dL, out.tendon_force_N, 1e-6 * out.tendon_force_N) << name << strain;
        }
        // A slack tendon and a fiber below optimal store nothing.
        const double l = 0.9 * ofl;
        const double cos_phi = std::cos(muscle.getPennation().calcPennationAngle(l));
        EXPECT_EQ(muscle.calcPotentialEnergy(l, l * cos_phi + 0.99 * tsl), 0.0) << name;
    }
}

TEST(ThelenMuscleEquilibrium, MatchesTheIndependentNewtonIterateForIterate) {
    struct Case {
        const char* muscle;
        double L, dL, a;
        double fiber_length_m, tendon_force_N;
        int iterations;
    };
    const Case cases[] = {
        {"BIClong", 0.39, 0.0, 0.05, 0.115222866033758, 31.21393833469517, 3},
        {"BIClong", 0.39, 0.2, 0.05, 0.11446552673020485, 52.849780278686346, -1},
        {"TRIlong", 0.28, 0.0, 0.05, 0.13848285502104632, 42.668531533617625, 3},
        {"TRIlong", 0.28, -0.1, 0.3, 0.1375793950578664, 134.21253632599175, 7},
    };
    for (const Case& c : cases) {
        const ThelenMuscle muscle = arm26Muscle(c.muscle);
        const EquilibriumResult r = muscle.calcEquilibrium(c.a, c.L, c.dL);
        ASSERT_EQ(r.status, EquilibriumResult::Status::Converged) << c.muscle;
        // The same iterates in the same order give the same doubles: measured equal to the
        // last bit; bounded as the closed forms.
        expectRelativeNear(r.fiber_length_m, c.fiber_length_m, kClosedForm, c.muscle);
        expectRelativeNear(r.tendon_force_N, c.tendon_force_N, kClosedForm, c.muscle);
        if (c.iterations >= 0) {
            EXPECT_EQ(r.iterations, c.iterations) << c.muscle;
        }
        const double tolerance_N = 1e-8 * muscle.getParameters().max_isometric_force;
        EXPECT_LT(std::abs(r.residual_N), tolerance_N) << c.muscle;
    }
}

TEST(ThelenMuscleEquilibrium, AStaticEquilibriumBalancesFiberAndTendon) {
    // At zero lengthening speed f_V = 1: the outputs at the solution must balance to the
    // solver's tolerance, 1e-8 F_o.
    for (const test::Arm26Muscle& m : test::arm26Muscles()) {
        const ThelenMuscle muscle(m.name, test::arm26Parameters(m));
        for (const double a : {0.01, 0.2, 1.0}) {
            const double L = m.optimal_fiber_length_m + 1.02 * m.tendon_slack_length_m;
            const EquilibriumResult r = muscle.calcEquilibrium(a, L, 0.0);
            ASSERT_EQ(r.status, EquilibriumResult::Status::Converged) << m.name << " " << a;
            const MuscleOutputs out = muscle.calcOutputs({a, r.fiber_length_m, L, 0.0});
            EXPECT_LT(std::abs(out.equilibrium_residual_N), 1e-8 * m.max_isometric_force_N)
                << m.name << " " << a;
            // f_V = 1 up to the residual's share of the active force.
            EXPECT_NEAR(out.force_velocity_multiplier, 1.0, 1e-6) << m.name << " " << a;
            EXPECT_EQ(r.tendon_force_N, out.tendon_force_N) << m.name << " " << a;
        }
    }
}

TEST(ThelenMuscleEquilibrium, AShortPathLeavesTheFiberAtItsMinimumLength) {
    // A pennated muscle on a path shorter than its minimum fiber along the tendon: no
    // equilibrium exists, and OpenSim leaves the fiber at its bound.
    const ThelenMuscle triceps = arm26Muscle("TRIlong");
    const double lmin = triceps.getMinimumFiberLength();
    const EquilibriumResult r = triceps.calcEquilibrium(1.0, 0.5 * lmin, 0.0);
    EXPECT_EQ(r.status, EquilibriumResult::Status::FiberAtMinimumLength);
    EXPECT_EQ(r.fiber_length_m, lmin);
    EXPECT_THROW(triceps.calcEquilibrium(NAN, 0.3, 0.0), MuscleCannotEquilibrateError);
}

TEST(ThelenMuscleStates, DefaultsAndStoredValuesAreRawAsOpenSimWritesThem) {
    ThelenMuscleParameters p;
    p.default_activation = 0.001; // below a_min: stored as given
    p.default_fiber_length = 0.05;
    const ThelenMuscle muscle("m", p);
    EXPECT_EQ(muscle.getDefaultActivationState(), 0.001);
    EXPECT_EQ(muscle.getDefaultFiberLengthState(), 0.05);
    EXPECT_EQ(muscle.toActivationState(1.5), 1.5);
    EXPECT_EQ(muscle.getMinimumFiberLength(), 0.0); // not pennated: h = 0
    // The muscle uses the clamped activation.
    EXPECT_EQ(muscle.calcOutputs({1.5, 0.1, 0.3, 0.0}).activation, 1.0);
    EXPECT_EQ(muscle.calcOutputs({0.001, 0.1, 0.3, 0.0}).activation, 0.01);
    // Thelen2003Muscle's own activation defaults.
    EXPECT_EQ(muscle.getActivationDynamics().getParameters().activation_time_constant_s, 0.015);
    EXPECT_EQ(muscle.getActivationDynamics().getParameters().deactivation_time_constant_s, 0.050);
}

TEST(ThelenMuscleParameters, EachOutOfRangeValueIsRefusedByName) {
    struct Bad {
        const char* property;
        void (*set)(ThelenMuscleParameters&);
        const char* allowed;
    };
    const Bad bad[] = {
        {"FmaxTendonStrain", [](ThelenMuscleParameters& p) { p.FmaxTendonStrain = 0.0; }, "> 0"},
        {"FmaxMuscleStrain", [](ThelenMuscleParameters& p) { p.FmaxMuscleStrain = -1.0; }, "> 0"},
        {"KshapeActive", [](ThelenMuscleParameters& p) { p.KshapeActive = NAN; }, "> 0"},
        {"KshapePassive", [](ThelenMuscleParameters& p) { p.KshapePassive = 1e300; }, "100"},
        {"Af", [](ThelenMuscleParameters& p) { p.force_velocity.Af = 0.0; }, "> 0"},
        {"Flen", [](ThelenMuscleParameters& p) { p.force_velocity.Flen = 1.0; }, "> 1"},
        {"fv_linear_extrap_threshold",
         [](ThelenMuscleParameters& p) { p.force_velocity.fv_linear_extrap_threshold = 0.5; },
         "1/Flen"},
        {"minimum_activation",
         [](ThelenMuscleParameters& p) { p.activation.minimum_activation = 0.005; }, ">= 0.01"},
        {"min_control", [](ThelenMuscleParameters& p) { p.min_control = 0.0; },
         ">= minimum_activation"},
        {"max_isometric_force", [](ThelenMuscleParameters& p) { p.max_isometric_force = 0.0; },
         "N"},
        {"pennation_angle_at_optimal",
         [](ThelenMuscleParameters& p) { p.pennation_angle_at_optimal = 2.0; }, "pi/2"},
        {"deactivation_time_constant",
         [](ThelenMuscleParameters& p) { p.activation.deactivation_time_constant_s = 0.0; }, "s"},
    };
    for (const Bad& b : bad) {
        ThelenMuscleParameters p;
        b.set(p);
        try {
            ThelenMuscle("TRIlong", p);
            ADD_FAILURE() << b.property << " accepted";
        } catch (const InvalidParameterError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find(std::string("TRIlong: ") + b.property + " = "),
                      std::string::npos)
                << message;
            EXPECT_NE(message.find(b.allowed), std::string::npos) << message;
        }
    }
}

} // namespace
} // namespace musclesim
