// A pure transmission delay on a sensed signal (simbody/ReflexSensor.h through Simbody's
// Measure_<double>::Delay, its history committed only on accepted steps): a delayed harmonic
// oscillation is the shifted analytic one within the linear-interpolation bound, with every
// integrator the app offers; before the delay has passed it reads the initial value.

#include "musclesim/integrators/BogackiShampineIntegrator.h"
#include "musclesim/integrators/BogackiShampineRosenbrockIntegrator.h"
#include "musclesim/simbody/ReflexSensor.h"

#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <functional>
#include <memory>

namespace musclesim {
namespace {

using namespace SimTK;

// A rod on a pin without gravity held by a linear torsional spring: q(t) = A cos(ω t).
constexpr double kInertia_kgm2 = 0.02;
constexpr double kStiffness_Nmprad = 0.02 * 4.0 * M_PI * M_PI; // ω = 2π rad/s: one swing per second
constexpr double kOmega_radps = 2.0 * M_PI;
constexpr double kAmplitude_rad = 0.5;
constexpr double kDelay_s = 0.025; // not a multiple of the 10 ms reports: t - d is between entries
constexpr double kMaxStep_s = kDelay_s / 4; // the cap simulate() applies

struct Oscillator {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Pin pin{matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(1.0, Vec3(0), Inertia(kInertia_kgm2))),
                           Transform()};
    Force::MobilityLinearSpring spring{forces, pin, MobilizerUIndex(0), kStiffness_Nmprad, 0.0};
    Measure_<double> angle = makeReflexSensor(forces, MuscleForce(), ReflexInput::JointAngle, pin);
    Measure_<double>::Delay delayed{forces, angle, kDelay_s};

    State initialState() {
        system.realizeTopology();
        State state = system.getDefaultState();
        pin.setOneQ(state, 0, kAmplitude_rad);
        // The history's first entry, as BuiltModel::makeInitialState makes it.
        system.realize(state, Stage::Acceleration);
        state.autoUpdateDiscreteVariables();
        state.updTime() = state.getTime();
        return state;
    }
};

/// Linear interpolation between history entries at most h apart misses a signal with
/// |f''| <= A ω² by at most h² A ω² / 8 (9.6e-5 rad with h = d/4 = 6.25 ms); the integrators' own
/// error at accuracy 1e-9 is far below that.
constexpr double kInterpolationBound_rad =
    kMaxStep_s * kMaxStep_s * kAmplitude_rad * kOmega_radps * kOmega_radps / 8.0;

/// The worst |delayed − A cos(ω(t − d))| over accepted steps to 2 s, from `step_to(t)`, which
/// advances the integrator and returns its state.
double worstDelayError(const std::function<const State&(double)>& step_to, Oscillator& o,
                       int& steps) {
    double worst = 0.0;
    steps = 0;
    for (double t_report = 0.01; t_report <= 2.0 + 1e-12; t_report += 0.01) {
        const State& s = step_to(t_report);
        o.system.realize(s, Stage::Time);
        const double t = s.getTime();
        const double expected =
            kAmplitude_rad * std::cos(kOmega_radps * std::max(0.0, t - kDelay_s));
        worst = std::max(worst, std::fabs(o.delayed.getValue(s) - expected));
        ++steps;
    }
    return worst;
}

/// The worst delayed error of one integrator on a fresh oscillator: `make(system, initial)`
/// configures and initializes it and returns its step_to function.
template <class Make> double worstDelayErrorOf(const char* name, Make&& make) {
    Oscillator o;
    const State initial = o.initialState();
    const std::function<const State&(double)> step_to = make(o.system, initial);
    int reports = 0;
    const double worst = worstDelayError(step_to, o, reports);
    std::cout << "[ measured ] " << name << ": worst delayed error " << worst << " rad (bound "
              << kInterpolationBound_rad << ")\n";
    return worst;
}

TEST(DelayedSensor, ADelayedOscillationIsTheShiftedAnalyticOneWithEveryIntegrator) {
    const double bs23 = worstDelayErrorOf("bs23", [](const System& system, const State& initial) {
        auto integrator = std::make_shared<BogackiShampineIntegrator>(system);
        integrator->setAccuracy(1e-9);
        integrator->setMaximumStepSize(kMaxStep_s);
        integrator->initialize(initial);
        return [integrator](double t) -> const State& {
            while (integrator->getTime() < t - 1e-12) {
                integrator->step(t);
            }
            return integrator->getState();
        };
    });
    EXPECT_LT(bs23, kInterpolationBound_rad);
    EXPECT_GT(bs23, 0.0); // it is an interpolation, not an exact copy of the signal
    const double w =
        worstDelayErrorOf("Rosenbrock-W", [](const System& system, const State& initial) {
            auto integrator = std::make_shared<BogackiShampineRosenbrockIntegrator>(system);
            integrator->setAccuracy(1e-9);
            integrator->setMaximumStepSize(kMaxStep_s);
            integrator->setStateHasHistory(true);
            integrator->setMode(BogackiShampineRosenbrockIntegrator::Mode::RosenbrockOnly);
            integrator->initialize(initial);
            return [integrator](double t) -> const State& { return integrator->advanceTo(t); };
        });
    EXPECT_LT(w, kInterpolationBound_rad);
    const double rkm =
        worstDelayErrorOf("rk-merson", [](const System& system, const State& initial) {
            auto integrator = std::make_shared<RungeKuttaMersonIntegrator>(system);
            integrator->setAccuracy(1e-9);
            integrator->setMaximumStepSize(kMaxStep_s);
            integrator->initialize(initial);
            return [integrator](double t) -> const State& {
                integrator->stepTo(t);
                return integrator->getState();
            };
        });
    EXPECT_LT(rkm, kInterpolationBound_rad);
}

TEST(DelayedSensor, BeforeTheDelayHasPassedItReadsTheInitialValue) {
    Oscillator o;
    const State initial = o.initialState();
    BogackiShampineIntegrator integrator(o.system);
    integrator.setAccuracy(1e-9);
    integrator.setMaximumStepSize(kMaxStep_s);
    integrator.initialize(initial);
    while (integrator.getTime() < 0.024) {
        integrator.step(0.024);
        const State& s = integrator.getState();
        o.system.realize(s, Stage::Time);
        EXPECT_EQ(o.delayed.getValue(s), kAmplitude_rad) << s.getTime();
        EXPECT_LT(o.angle.getValue(s), kAmplitude_rad); // while the rod itself has moved
    }
}

} // namespace
} // namespace musclesim
