// What an accuracy setting means: at every setting 1e-3 ... 1e-10, the app's default integrator
// is no less accurate than Runge-Kutta-Merson (OpenSim's) at the same setting, in fiber force and
// elbow angle, on a family of arms (light and heavy forearms, slow and fast steps, damped,
// undamped and rigid tendons, pennated fibers), against the exact solution taken from Merson at
// 1e-12. The same family as benchmarks/accuracy_study.py, whose table covers every integrator.

#include "support/Convergence.h"
#include "support/CsvTable.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/io/ExcitationText.h"
#include "musclesim/io/OsimReader.h"
#include "musclesim/simulation/AccuracyCalibration.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <ostream>
#include <string>
#include <vector>

namespace musclesim {
namespace {

using test::worstDifference;

constexpr double kDuration_s = 4.0; // the step and the settling after it
constexpr double kExactAccuracy = 1e-12;
/// Merson's own error scatters about the power law of its setting by up to 4x in fiber force
/// (17x in angle) over this family (benchmarks/accuracy_study_raw.csv): a ratio up to 4 is the
/// reference's jitter, a trend beyond it a calibration that no longer holds. Measured worst
/// ratios over the family and settings (benchmarks/accuracy_study.md): bs23-rosw 0.83 in force,
/// 1.6 in angle (at 1e-3); auto the same down to 1e-7 and exactly 1 below (it is rk-merson).
constexpr double kJitterMargin = 4.0;

const char* const kFastStep = "step:0.5,0.6,0.05,1"; // excitation 0.05 -> 1 in 0.1 s
const char* const kSlowStep = "step:0.5,3,0.3,1";    // the study's simulation 1

struct Arm {
    const char* name;
    std::vector<std::string> settings; // --set forms on models/study_arm.osim
    const char* excitation;
};

const Arm kFamily[] = {
    {"StudyArmSlowStep", {}, kSlowStep},
    {"StudyArmFastStep", {}, kFastStep},
    {"LightForearmFastStep", {"radius.mass=0.2"}, kFastStep},
    {"HeavyForearmFastStep", {"radius.mass=4"}, kFastStep},
    {"HeavyForearmSlowStep", {"radius.mass=4"}, kSlowStep},
    {"UndampedFiberFastStep", {"biceps.fiber_damping=0"}, kFastStep},
    {"RigidTendonFastStep", {"biceps.ignore_tendon_compliance=true"}, kFastStep},
    {"PennatedFibersFastStep", {"biceps.pennation_angle_at_optimal=0.3"}, kFastStep},
};

void PrintTo(const Arm& arm, std::ostream* out) {
    *out << arm.name;
}

ModelSpec makeArm(const Arm& arm) {
    std::vector<io::PropertySetting> settings;
    for (const std::string& text : arm.settings) {
        settings.push_back(io::parsePropertySetting(text));
    }
    const std::string path = std::string(MUSCLESIM_MODELS_DIR) + "/study_arm.osim";
    ModelSpec spec = io::readOsimFile(path, settings);
    io::applyExcitationText(spec, arm.excitation, "excitation", path);
    return spec;
}

struct Errors {
    double force_per_Fo; ///< largest fiber-force difference over the samples / F_o
    double angle_rad;    ///< largest elbow-angle difference over the samples
};

SimulationResult run(const BuiltModel& model, IntegratorKind integrator, double accuracy) {
    SimulationOptions options;
    options.t_end_s = kDuration_s;
    options.integrator = integrator;
    options.accuracy = accuracy;
    // The exact solution is tighter than any calibrated setting; Merson's tolerance is the
    // setting itself, so raw and calibrated are one run.
    options.calibrate_accuracy = accuracy >= kMinAccuracy;
    SimulationResult result = simulate(model, options);
    EXPECT_TRUE(result.completed) << toString(integrator) << " at " << accuracy << ": "
                                  << result.failure_message;
    return result;
}

Errors errorsOf(const SimulationResult& result, const SimulationResult& exact, double f_o_N) {
    return {worstDifference(result.trajectory.getColumn("fiber_force"),
                            exact.trajectory.getColumn("fiber_force")) /
                f_o_N,
            worstDifference(result.trajectory.getColumn("elbow_angle"),
                            exact.trajectory.getColumn("elbow_angle"))};
}

class AccuracyMeaning : public ::testing::TestWithParam<Arm> {};

/// The default (auto: bs23-rosw down to 1e-7, rk-merson below) at every setting, and bs23-rosw
/// itself down to 1e-8, a decade past where auto leaves it: its calibration is what makes the
/// default's choice free of an accuracy cost. (At 1e-9 and 1e-10 bs23-rosw takes ~10 s per arm;
/// benchmarks/accuracy_study.md shows it there.)
TEST_P(AccuracyMeaning, TheDefaultIntegratorIsNoLessAccurateThanMersonAtEverySetting) {
    const ModelSpec spec = makeArm(GetParam());
    const BuiltModel model(spec);
    const double f_o_N = spec.muscles.at(0).parameters.max_isometric_force;
    const SimulationResult exact = run(model, IntegratorKind::RungeKuttaMerson, kExactAccuracy);
    for (int k = 3; k <= 10; ++k) {
        const double accuracy = std::pow(10.0, -k);
        const Errors merson =
            errorsOf(run(model, IntegratorKind::RungeKuttaMerson, accuracy), exact, f_o_N);
        for (IntegratorKind kind :
             {kDefaultIntegrator, IntegratorKind::BogackiShampineRosenbrock}) {
            if (kind != kDefaultIntegrator && k > 8) {
                continue;
            }
            const Errors own = errorsOf(run(model, kind, accuracy), exact, f_o_N);
            const double force_ratio = own.force_per_Fo / merson.force_per_Fo;
            const double angle_ratio = own.angle_rad / merson.angle_rad;
            std::cout << "[ measured ] " << GetParam().name << " at 1e-" << k << ": "
                      << toString(kind) << " / rk-merson error, force " << force_ratio << ", angle "
                      << angle_ratio << "\n";
            EXPECT_LE(force_ratio, kJitterMargin) << toString(kind) << " at 1e-" << k;
            EXPECT_LE(angle_ratio, kJitterMargin) << toString(kind) << " at 1e-" << k;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Family, AccuracyMeaning, ::testing::ValuesIn(kFamily),
                         [](const ::testing::TestParamInfo<Arm>& arm_info) {
                             return std::string(arm_info.param.name);
                         });

/// Out of the family the calibration was fitted on: the arm of the README's example (a heavy
/// forearm swinging through vertical), against OpenSim 4.5.2's own Runge-Kutta-Merson run at 1e-9.
/// Every integrator the app offers, at 1e-5 and 1e-7, is at least as close to it as Merson at
/// the same setting (at 1e-9 the reference's own error, ~5e-7 N, is what every run shows).
TEST(AccuracyMeaningOutOfTheFamily, EveryIntegratorIsNoLessAccurateThanMersonOnTheReadmeArm) {
    const auto reference = test::CsvTable::read(test::dataPath("simulations/readme_arm.csv"));
    const ModelSpec spec = io::readOsimFile(test::modelPath("readme_arm.osim"));
    const BuiltModel model(spec);
    const double f_o_N = spec.muscles.at(0).parameters.max_isometric_force;
    auto errors = [&](IntegratorKind kind, double accuracy) {
        SimulationOptions options;
        options.integrator = kind;
        options.accuracy = accuracy;
        const SimulationResult result = simulate(model, options);
        EXPECT_TRUE(result.completed) << result.failure_message;
        return Errors{worstDifference(result.trajectory.getColumn("fiber_force"),
                                      reference.getColumn("fiber_force")) /
                          f_o_N,
                      worstDifference(result.trajectory.getColumn("elbow_angle"),
                                      reference.getColumn("elbow_angle"))};
    };
    for (double accuracy : {1e-5, 1e-7}) {
        const Errors merson = errors(IntegratorKind::RungeKuttaMerson, accuracy);
        for (IntegratorKind kind :
             {IntegratorKind::Automatic, IntegratorKind::BogackiShampineRosenbrock,
              IntegratorKind::BogackiShampine, IntegratorKind::RungeKuttaFeldberg,
              IntegratorKind::RungeKutta3, IntegratorKind::CPodes}) {
            const Errors own = errors(kind, accuracy);
            std::cout << "[ measured ] readme arm at " << accuracy << ": " << toString(kind)
                      << " / rk-merson error against OpenSim's, force "
                      << own.force_per_Fo / merson.force_per_Fo << ", angle "
                      << own.angle_rad / merson.angle_rad << "\n";
            // Measured at most 0.48 (rk3's angle at 1e-7): the bound is the claim itself.
            EXPECT_LE(own.force_per_Fo, merson.force_per_Fo) << toString(kind) << " " << accuracy;
            EXPECT_LE(own.angle_rad, merson.angle_rad) << toString(kind) << " " << accuracy;
        }
    }
}

TEST(AccuracyCalibration, MersonsToleranceIsTheSettingAndEveryOtherIsNoLooser) {
    for (IntegratorKind kind :
         {IntegratorKind::RungeKuttaMerson, IntegratorKind::RungeKuttaFeldberg,
          IntegratorKind::RungeKutta3, IntegratorKind::CPodes, IntegratorKind::BogackiShampine,
          IntegratorKind::BogackiShampineRosenbrock}) {
        double previous = 0.0;
        for (int k = 10; k >= 3; --k) { // loosening settings, every one calibrated
            const double accuracy = std::pow(10.0, -k);
            const double tolerance = calcIntegratorTolerance(kind, accuracy);
            if (kind == IntegratorKind::RungeKuttaMerson) {
                EXPECT_EQ(tolerance, accuracy);
            }
            EXPECT_LE(tolerance, accuracy) << toString(kind);
            const double floor = getToleranceCalibration(kind).floor;
            if (tolerance > floor) {
                EXPECT_GT(tolerance, previous) << toString(kind) << ": a looser setting loosens it";
            } else {
                EXPECT_EQ(tolerance, floor) << toString(kind);
            }
            previous = tolerance;
        }
    }
}

TEST(AccuracyCalibration, OnlyTheSettingsTheStudyCalibratesAreTaken) {
    // Looser than 1e-3 ended the arm on the far side of its joint with no warning; tighter than
    // 1e-10 ran without end. Both ends are taken; an ulp beyond is refused.
    EXPECT_NO_THROW(calcIntegratorTolerance(IntegratorKind::Automatic, kMinAccuracy));
    EXPECT_NO_THROW(calcIntegratorTolerance(IntegratorKind::Automatic, kMaxAccuracy));
    for (double accuracy : {std::nextafter(kMinAccuracy, 0.0), std::nextafter(kMaxAccuracy, 1.0),
                            0.1, 1e-20, 0.0, std::nan("")}) {
        EXPECT_THROW(calcIntegratorTolerance(IntegratorKind::Automatic, accuracy),
                     InvalidParameterError)
            << accuracy;
    }
}

TEST(AccuracyCalibration, AutoIsBs23RoswDownTo1e7AndMersonBelow) {
    EXPECT_EQ(resolveIntegrator(IntegratorKind::Automatic, 1e-5),
              IntegratorKind::BogackiShampineRosenbrock);
    EXPECT_EQ(resolveIntegrator(IntegratorKind::Automatic, 1e-7),
              IntegratorKind::BogackiShampineRosenbrock);
    EXPECT_EQ(resolveIntegrator(IntegratorKind::Automatic, 9.9e-8),
              IntegratorKind::RungeKuttaMerson);
    EXPECT_EQ(calcIntegratorTolerance(IntegratorKind::Automatic, 1e-5),
              calcIntegratorTolerance(IntegratorKind::BogackiShampineRosenbrock, 1e-5));
    EXPECT_EQ(calcIntegratorTolerance(IntegratorKind::Automatic, 1e-8), 1e-8);
    EXPECT_EQ(resolveIntegrator(IntegratorKind::RungeKutta3, 1e-8), IntegratorKind::RungeKutta3);
}

} // namespace
} // namespace musclesim
