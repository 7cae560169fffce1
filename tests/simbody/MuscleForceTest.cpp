// MuscleForce in a Simbody system: its states, path geometry against closed forms and finite
// differences, Newton's third law, power, the equilibrium at every sampled row, energy of the
// unactuated arm, the formulations' limits, and what happens when things go wrong.

#include "support/FailingExcitation.h"
#include "support/UnactuatedArm.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/simulation/Simulation.h"
#include "musclesim/support/Log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace musclesim {
namespace {

using SimTK::Stage;
using SimTK::State;
using SimTK::Vec3;

// The study arm's geometry: origin at the shoulder, 0.32 m above the elbow along the humerus;
// insertion 0.11 m from the elbow along the radius. With the elbow at angle q (0 = forearm along
// the humerus, hanging down) the two sides meet at π − q, so
//   L(q) = √(a² + b² + 2ab cos q),   r(q) = −dL/dq = ab sin q / L.
constexpr double kA_m = 0.32, kB_m = 0.11;
double analyticPathLength(double q) {
    return std::sqrt(kA_m * kA_m + kB_m * kB_m + 2 * kA_m * kB_m * std::cos(q));
}
double analyticMomentArm(double q) {
    return kA_m * kB_m * std::sin(q) / analyticPathLength(q);
}

const BuiltCoordinate& elbow(const BuiltModel& model) {
    return model.getCoordinates().at(1);
}

State stateAt(const BuiltModel& model, double q_rad, double u_radps) {
    State state = model.makeInitialState(false);
    elbow(model).body.setOneQ(state, 0, q_rad);
    elbow(model).body.setOneU(state, 0, u_radps);
    model.getSystem().realize(state, Stage::Velocity);
    return state;
}

TEST(MuscleForceStates, DefaultStateHoldsActivationAndFiberLength) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    const State state = model.makeInitialState(false);
    EXPECT_EQ(state.getNZ(), 2);
    EXPECT_EQ(biceps.getActivation(state), 0.05); // default_activation
    // default_fiber_length 0.1 m is below l_min = 0.4441 x 0.34 m, so the state starts at l_min.
    EXPECT_DOUBLE_EQ(biceps.getMuscle().getMinimumFiberLength(), 0.4441 * 0.34);
    EXPECT_DOUBLE_EQ(biceps.getFiberLength(state), 0.4441 * 0.34);
}

TEST(MuscleForceStates, JoiningASystemLogsTheMusclesNotesAndTheExcitationsWarnings) {
    // The physics core logs nothing; MuscleForce says once what it resolved or suspects.
    std::vector<std::string> infos, warnings;
    const LogSink previous = setLogSink([&](LogLevel level, const std::string& message) {
        (level == LogLevel::Warning ? warnings : infos).push_back(message);
    });
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].excitation = std::make_shared<StepExcitation>(
        StepExcitation::Parameters{3.0, 0.5, 0.3, 1.0}); // reversed
    const BuiltModel model(spec);
    setLogSink(previous);
    ASSERT_EQ(infos.size(), 1u);
    EXPECT_EQ(infos[0].rfind("biceps: ActiveForceLengthCurve.minimum_value 0.1 is used as 0", 0),
              0u)
        << infos[0];
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].rfind("biceps: StepFunction: transition_end_time 0.5 s is before", 0), 0u)
        << warnings[0];
}

TEST(MuscleForceStates, SettersClampAsOpenSimDoes) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    State state = model.makeInitialState(false);
    biceps.setActivation(state, 1.7);
    EXPECT_EQ(biceps.getActivation(state), 1.0);
    biceps.setActivation(state, -1.0);
    EXPECT_EQ(biceps.getActivation(state), 0.01);
    biceps.setFiberLength(state, 0.01);
    EXPECT_EQ(biceps.getFiberLength(state), biceps.getMuscle().getMinimumFiberLength());
    biceps.setFiberLength(state, 0.2);
    EXPECT_EQ(biceps.getFiberLength(state), 0.2);
}

TEST(MuscleForceStates, RigidTendonHasOnlyActivation) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].parameters.ignore_tendon_compliance = true;
    const BuiltModel model(spec);
    const State state = model.makeInitialState(true);
    EXPECT_EQ(state.getNZ(), 1);
    // The fiber spans the path less the slack tendon.
    EXPECT_NEAR(model.getMuscles()[0].getFiberLength(state), analyticPathLength(0.5 * M_PI) - 0.125,
                1e-15);
}

TEST(MuscleForceStates, EquilibrateSolvesTheStaticEquilibrium) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    State state = model.makeInitialState(false);
    const EquilibriumResult result = biceps.equilibrate(state);
    ASSERT_EQ(result.status, EquilibriumResult::Status::Converged);
    EXPECT_EQ(biceps.getFiberLength(state), result.fiber_length_m);
    model.getSystem().realize(state, Stage::Velocity);
    biceps.realizeOutputs(state);
    // At rest (path speed 0) the damped solve finds ṽ ≈ 0 and the residual within 1e-10 F_o.
    const MuscleOutputs& out = biceps.getOutputs(state);
    EXPECT_LE(std::abs(out.equilibrium_residual_N), 1e-10 * 109.0);
    EXPECT_NEAR(out.fiber_velocity_mps, 0.0, 1e-9);
}

/// A constant excitation that counts how often it is evaluated: once per muscle solution.
class CountingExcitation final : public ExcitationSource {
public:
    explicit CountingExcitation(std::shared_ptr<int> count) : m_count(std::move(count)) {}
    double calcValue(double) const override {
        ++*m_count;
        return 0.4;
    }
    std::unique_ptr<ExcitationSource> clone() const override {
        return std::make_unique<CountingExcitation>(*this);
    }
    std::string describe() const override { return "counting"; }

private:
    std::shared_ptr<int> m_count;
};

TEST(MuscleForceStates, GettersReadTheSolutionAndRefuseBeforeItExists) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    const State state = model.makeInitialState(true);
    model.getSystem().realize(state, Stage::Velocity);
    try {
        (void)biceps.getOutputs(state);
        FAIL() << "outputs read before the muscle was solved";
    } catch (const std::logic_error& e) {
        EXPECT_NE(std::string(e.what()).find("biceps: the muscle is not solved at this state; call "
                                             "realizeOutputs(state)"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(biceps.getPathKinematics(state), std::logic_error);
    EXPECT_THROW(biceps.getActivationDerivative(state), std::logic_error);
    model.getSystem().realize(state, Stage::Dynamics); // the force solves the muscle
    EXPECT_GT(biceps.getOutputs(state).tendon_force_N, 0.0);
}

TEST(MuscleForceStates, OneMuscleSolutionPerRealizationAndANewOneWhenZChanges) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    const auto count = std::make_shared<int>(0);
    spec.muscles[0].excitation = std::make_shared<CountingExcitation>(count);
    const BuiltModel model(spec);
    const MuscleForce& biceps = model.getMuscles().at(0);
    State state = model.makeInitialState(true);
    biceps.setFiberLength(state, 0.2);
    *count = 0;
    model.getSystem().realize(state, Stage::Acceleration);
    // The force (calcForce) and the state derivatives (realizeDynamics) share one solution:
    // no curve is evaluated twice within one realization.
    EXPECT_EQ(*count, 1);
    const double force_at_0_2_N = biceps.getOutputs(state).fiber_force_N;
    EXPECT_EQ(*count, 1);
    // Changing only a z (the fiber length) must invalidate it: a stale solution would keep the
    // old force. The getter only reads the cache, so it refuses until the muscle is solved again.
    biceps.setFiberLength(state, 0.21);
    EXPECT_THROW(biceps.getOutputs(state), std::logic_error);
    EXPECT_EQ(*count, 1);
    biceps.realizeOutputs(state);
    biceps.realizeOutputs(state); // solved once
    const MuscleOutputs& changed = biceps.getOutputs(state);
    EXPECT_EQ(*count, 2);
    EXPECT_EQ(changed.fiber_length_m, 0.21);
    EXPECT_NE(changed.fiber_force_N, force_at_0_2_N);
}

// ---- Path geometry ------------------------------------------------------------------------------

TEST(MusclePathGeometry, LengthAndMomentArmMatchTheClosedForm) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    for (double q = 0.1; q < 3.1; q += 0.25) {
        const State state = stateAt(model, q, 0.0);
        // Sums of squares and a square root on numbers ~0.3: a few ulps.
        EXPECT_NEAR(biceps.getPath().calcLength(state), analyticPathLength(q), 1e-15) << q;
        EXPECT_NEAR(biceps.calcMomentArm(state, elbow(model).body), analyticMomentArm(q), 1e-15)
            << q;
    }
}

TEST(MusclePathGeometry, AMomentArmAboutAMobilityThePinDoesNotHaveIsRefused) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    const State state = stateAt(model, 1.0, 0.0);
    EXPECT_NO_THROW(biceps.calcMomentArm(state, elbow(model).body, 0));
    for (int mobility : {1, -1}) {
        try {
            biceps.calcMomentArm(state, elbow(model).body, mobility);
            FAIL() << "mobility " << mobility << " of a pin was accepted";
        } catch (const std::out_of_range& e) {
            EXPECT_NE(std::string(e.what()).find("whose mobilizer has 1 (allowed: 0 to 0)"),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(MusclePathGeometry, MomentArmIsMinusTheLengthDerivative) {
    // Independent of the closed form: central differences of the path length in q.
    const BuiltModel model(makeArmModel(readmeArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    constexpr double h = 1e-6; // truncation h² L''' / 6 ~ 1e-13, rounding ε L / h ~ 1e-10
    for (double q = 0.2; q < 3.0; q += 0.4) {
        const double forward = biceps.getPath().calcLength(stateAt(model, q + h, 0.0));
        const double backward = biceps.getPath().calcLength(stateAt(model, q - h, 0.0));
        EXPECT_NEAR(biceps.calcMomentArm(stateAt(model, q, 0.0), elbow(model).body),
                    -(forward - backward) / (2 * h), 1e-9)
            << q;
    }
}

TEST(MusclePathGeometry, LengtheningSpeedIsMinusMomentArmTimesSpeed) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    const State state = stateAt(model, 1.1, -2.5);
    biceps.realizeOutputs(state);
    EXPECT_NEAR(biceps.getPathKinematics(state).lengthening_speed_mps,
                -analyticMomentArm(1.1) * -2.5, 1e-15);
}

// ---- Forces and power ---------------------------------------------------------------------------

TEST(MuscleForcePhysics, ForcesOnTheTwoBodiesAreEqualAndOppositeAlongThePath) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    // Equilibrated at high activation, so the tendon is well stretched.
    State state = model.makeInitialState(false);
    biceps.setActivation(state, 0.8);
    biceps.equilibrate(state);
    model.getSystem().realize(state, Stage::Dynamics);
    const double tension = biceps.getOutputs(state).tendon_force_N;
    ASSERT_GT(tension, 10.0);

    SimTK::Vector_<SimTK::SpatialVec> body_forces(model.getMatter().getNumBodies(),
                                                  SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particle_forces;
    SimTK::Vector mobility_forces(state.getNU(), 0.0);
    biceps.calcForceContribution(state, body_forces, particle_forces, mobility_forces);
    const auto humerus = model.getBody("humerus").getMobilizedBodyIndex();
    const auto radius = model.getBody("radius").getMobilizedBodyIndex();
    const Vec3 f_humerus = body_forces[humerus][1], f_radius = body_forces[radius][1];
    // Sums of a few products of O(100) N forces: 1e-12 N.
    EXPECT_NEAR((f_humerus + f_radius).norm(), 0.0, 1e-12);
    EXPECT_NEAR(f_radius.norm(), tension, 1e-12);
    // The net moment about Ground's origin vanishes too: both act along the same line. (Simbody
    // gives each body's moment about its own origin; shift both to Ground's.)
    const Vec3 p_h = model.getBody("humerus").getBodyOriginLocation(state);
    const Vec3 p_r = model.getBody("radius").getBodyOriginLocation(state);
    const Vec3 net_moment =
        body_forces[humerus][0] + p_h % f_humerus + body_forces[radius][0] + p_r % f_radius;
    EXPECT_NEAR(net_moment.norm(), 0.0, 1e-12);
    // The radius is pulled toward the origin point on the humerus.
    const Vec3 p_origin =
        model.getBody("humerus").findStationLocationInGround(state, Vec3(0, 0.32, 0));
    const Vec3 p_insertion =
        model.getBody("radius").findStationLocationInGround(state, Vec3(0, 0.14, 0));
    EXPECT_NEAR((f_radius - tension * (p_origin - p_insertion).normalize()).norm(), 0.0, 1e-12);
}

TEST(MuscleForcePhysics, PowerIntoTheBodiesIsTensionTimesShorteningSpeed) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    const MuscleForce& biceps = model.getMuscles().at(0);
    State state = model.makeInitialState(true);
    elbow(model).body.setOneU(state, 0, 1.7); // flexing: the muscle shortens
    biceps.setActivation(state, 0.6);
    model.getSystem().realize(state, Stage::Dynamics);
    const MuscleOutputs& out = biceps.getOutputs(state);

    // Power of the applied point forces, from the bodies' station velocities.
    const Vec3 p_o(0, 0.32, 0), p_i(0, 0.14, 0);
    const auto& humerus = model.getBody("humerus");
    const auto& radius = model.getBody("radius");
    const Vec3 e = (humerus.findStationLocationInGround(state, p_o) -
                    radius.findStationLocationInGround(state, p_i))
                       .normalize();
    const double power_W =
        ~(out.tendon_force_N * e) * radius.findStationVelocityInGround(state, p_i) +
        ~(-out.tendon_force_N * e) * humerus.findStationVelocityInGround(state, p_o);
    const double shortening_speed_mps = -biceps.getPathKinematics(state).lengthening_speed_mps;
    ASSERT_GT(shortening_speed_mps, 0.01);
    EXPECT_NEAR(power_W, out.tendon_force_N * shortening_speed_mps, 1e-12);
    // OpenSim's muscle_power, −T dL/dt, is that same power delivered to the skeleton.
    EXPECT_NEAR(out.muscle_power_W, power_W, 1e-12);
    // The generalized force is moment arm times tension.
    SimTK::Vector_<SimTK::SpatialVec> body_forces(model.getMatter().getNumBodies(),
                                                  SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particle_forces;
    SimTK::Vector mobility_forces(state.getNU(), 0.0), tau;
    biceps.calcForceContribution(state, body_forces, particle_forces, mobility_forces);
    model.getMatter().multiplyBySystemJacobianTranspose(state, body_forces, tau);
    EXPECT_NEAR(tau[elbow(model).body.getFirstUIndex(state)],
                biceps.calcMomentArm(state, elbow(model).body) * out.tendon_force_N, 1e-12);
}

TEST(MuscleForcePhysics, EquilibriumHoldsAtEverySampledRow) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.accuracy = 1e-6;
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    const auto along = result.trajectory.getColumn("fiber_force_along_tendon");
    const auto tendon = result.trajectory.getColumn("tendon_force");
    for (std::size_t i = 0; i < along.size(); ++i) {
        // The damped fiber-velocity Newton stops at |residual| <= 1e-10 F_o.
        EXPECT_LE(std::abs(along[i] - tendon[i]), 1e-10 * 109.0) << "row " << i;
    }
}

TEST(MuscleForcePhysics, ArmWithoutMuscleConservesEnergy) {
    const BuiltModel model(test::unactuatedArm(2.0, 1.5));
    const auto& system = model.getSystem();
    SimTK::RungeKuttaMersonIntegrator integrator(system);
    integrator.setAccuracy(1e-9);
    integrator.initialize(model.makeInitialState(false));
    system.realize(integrator.getState(), Stage::Dynamics);
    const double energy0 = system.calcEnergy(integrator.getState());
    double worst_drift = 0.0;
    for (double t = 0.1; t <= 10.0 + 1e-9; t += 0.1) {
        integrator.stepTo(t);
        system.realize(integrator.getState(), Stage::Dynamics);
        worst_drift =
            std::max(worst_drift, std::abs(system.calcEnergy(integrator.getState()) - energy0));
    }
    // Measured: 1.2e-8 J of 5.5 J (2.2e-9 relative) over 10 s at accuracy 1e-9; bound ~10x that.
    // A force that added or removed energy (a wrong sign, a missing term) shows far above it.
    std::cout << "[ measured ] energy drift " << worst_drift << " J of " << energy0 << " J\n";
    EXPECT_LT(worst_drift, 2e-8 * std::abs(energy0));
}

TEST(MuscleForceFormulations, StiffTendonApproachesTheRigidTendon) {
    // The elastic tendon's stretch scales with its compliance, so as strain_at_one_norm_force
    // halves, the difference from the rigid-tendon trajectory must roughly halve (first order).
    const double t_end = 0.6;
    auto elbowAngleAtEnd = [&](bool rigid, double strain) {
        ModelSpec spec = makeArmModel(studyArmParameters());
        spec.muscles[0].parameters.ignore_tendon_compliance = rigid;
        spec.muscles[0].parameters.tendon_force_length.strain_at_one_norm_force = strain;
        spec.muscles[0].excitation =
            std::make_shared<StepExcitation>(StepExcitation::Parameters{0.05, 0.3, 0.3, 1.0});
        const BuiltModel model(spec);
        SimulationOptions options;
        options.t_end_s = t_end;
        options.output_interval_s = t_end;
        options.accuracy = 1e-8;
        const SimulationResult result = simulate(model, options);
        EXPECT_TRUE(result.completed) << result.failure_message;
        return result.trajectory.getColumn("elbow_angle").back();
    };
    const double rigid = elbowAngleAtEnd(true, 0.049);
    const double d1 = std::abs(elbowAngleAtEnd(false, 0.02) - rigid);
    const double d2 = std::abs(elbowAngleAtEnd(false, 0.01) - rigid);
    const double d3 = std::abs(elbowAngleAtEnd(false, 0.005) - rigid);
    std::cout << "[ measured ] |elbow angle - rigid| at strain 0.02, 0.01, 0.005: " << d1 << ", "
              << d2 << ", " << d3 << " rad\n";
    EXPECT_GT(d1, d2);
    EXPECT_GT(d2, d3);
    EXPECT_NEAR(d3 / d2, 0.5, 0.15); // first-order convergence, with a margin for the curve shape
    EXPECT_LT(d3, 0.02);
}

TEST(MuscleForceFormulations, UndampedAndRigidModelsSimulate) {
    for (const bool rigid : {false, true}) {
        ModelSpec spec = makeArmModel(studyArmParameters());
        spec.muscles[0].parameters.fiber_damping = 0.0;
        spec.muscles[0].parameters.ignore_tendon_compliance = rigid;
        const BuiltModel model(spec);
        EXPECT_EQ(
            dynamic_cast<const MillardMuscle&>(model.getMuscles()[0].getMuscle()).getFormulation(),
            rigid ? MillardFormulation::RigidTendon : MillardFormulation::ElasticUndamped);
        SimulationOptions options;
        options.t_end_s = 2.0;
        const SimulationResult result = simulate(model, options);
        ASSERT_TRUE(result.completed) << result.failure_message;
        for (double force : result.trajectory.getColumn("tendon_force")) {
            ASSERT_TRUE(std::isfinite(force));
            ASSERT_GE(force, 0.0);
        }
        // Excitation rises from 0.3 toward 1 from t = 0.5 s: the arm flexes.
        const auto angle = result.trajectory.getColumn("elbow_angle");
        EXPECT_GT(angle.back(), angle[50]);
    }
}

// ---- When things go wrong -----------------------------------------------------------------------

TEST(SimulationTrouble, FiberAtMinimumLengthIsReportedOnceAndTheRunGoesOn) {
    ArmParameters arm = studyArmParameters();
    arm.initial_elbow_angle_rad = 2.8; // so flexed that the path is shorter than l_min + l_s
    arm.excitation = {0.0, 0.1, 1.0, 1.0};
    const BuiltModel model(makeArmModel(arm));
    SimulationOptions options;
    options.t_end_s = 1.0;
    options.accuracy = 1e-6;
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    ASSERT_EQ(result.warnings.size(), 1u);
    EXPECT_EQ(result.warnings[0].time_s, 0.0);
    EXPECT_NE(result.warnings[0].message.find("biceps: fiber at its minimum length"),
              std::string::npos);
    EXPECT_NE(result.warnings[0].message.find("elbow_coord_0 = 2.8 rad"), std::string::npos);
    // While clamped the fiber exerts nothing and gravity extends the elbow.
    EXPECT_LT(result.trajectory.getColumn("elbow_angle")[20], 2.8);
}

TEST(SimulationTrouble, InitialWarningsComeFirstInMuscleOrderThenTheRunsInTimeOrder) {
    // Two undamped muscles (active force-length floor 0.1) whose tendons are slacker than their
    // paths are long: neither can equilibrate (the fiber out-pulls a slack tendon even at its
    // minimum length), both start there and are clamped from the first sample on.
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].parameters.tendon_slack_length = 0.5;
    spec.muscles[0].parameters.fiber_damping = 0.0;
    MuscleSpec second = spec.muscles[0];
    second.name = "brachialis";
    spec.muscles.push_back(second);
    const BuiltModel model(spec);
    SimulationOptions options;
    options.t_end_s = 0.1;
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    ASSERT_EQ(result.warnings.size(), 4u);
    EXPECT_EQ(
        result.warnings[0].message.rfind("biceps: the initial equilibrium did not converge", 0), 0u)
        << result.warnings[0].message;
    EXPECT_EQ(
        result.warnings[1].message.rfind("brachialis: the initial equilibrium did not converge", 0),
        0u)
        << result.warnings[1].message;
    EXPECT_EQ(result.warnings[2].message.rfind("biceps: fiber at its minimum length", 0), 0u)
        << result.warnings[2].message;
    EXPECT_EQ(result.warnings[3].message.rfind("brachialis: fiber at its minimum length", 0), 0u)
        << result.warnings[3].message;
    for (std::size_t k = 1; k < result.warnings.size(); ++k) {
        EXPECT_LE(result.warnings[k - 1].time_s, result.warnings[k].time_s);
    }
}

TEST(SimulationTrouble, ARunThatCannotGoOnStopsWithTimeAndStateAndKeepsItsRows) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles[0].excitation = std::make_shared<test::FailingExcitation>(0.5);
    const BuiltModel model(spec);
    SimulationOptions options;
    options.t_end_s = 2.0;
    options.accuracy = 1e-6;
    const SimulationResult result = simulate(model, options);
    EXPECT_FALSE(result.completed);
    EXPECT_LT(result.stopped_at_s, 0.5);
    EXPECT_GT(result.stopped_at_s, 0.49);
    // Rows at 0, 0.01, ..., 0.49 s were computed and kept.
    EXPECT_EQ(result.trajectory.getNumRows(), 50u);
    EXPECT_NE(result.failure_message.find("integration stopped at t = 0.4"), std::string::npos)
        << result.failure_message;
    EXPECT_NE(result.failure_message.find("biceps.activation = "), std::string::npos)
        << result.failure_message;
}

TEST(SimulationTrouble, BadOptionsAreRefusedWithTheirRange) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.output_interval_s = 0.0;
    try {
        simulate(model, options);
        FAIL();
    } catch (const InvalidParameterError& e) {
        EXPECT_STREQ(e.what(), "simulation: output_interval = 0 is out of range; allowed: "
                               "output_interval > 0 s");
    }
    options = {};
    options.accuracy = 2.0;
    EXPECT_THROW(simulate(model, options), InvalidParameterError);
    options.accuracy = 0.1; // beyond the calibrated settings
    EXPECT_THROW(simulate(model, options), InvalidParameterError);
    options.calibrate_accuracy = false; // a raw tolerance of 0.1 is the integrator's to take
    EXPECT_NO_THROW(checkSimulationOptions(options));
}

TEST(SimulationTrouble, ARunFromALaterTimeSamplesFromThatTime) {
    // simulateFrom used to assume t0 = 0: from a state at 1 s it sampled 0.01, 0.02, ... again.
    const BuiltModel model(makeArmModel(studyArmParameters()));
    State initial = model.makeInitialState(true);
    initial.updTime() = 1.0;
    SimulationOptions options;
    options.t_end_s = 1.5;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    const SimulationResult result = simulateFrom(model, initial, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    const std::vector<double> t = result.trajectory.getColumn("time");
    ASSERT_EQ(t.size(), 51u); // 1.00, 1.01, ..., 1.50 s
    EXPECT_EQ(t.front(), 1.0);
    EXPECT_NEAR(t[1], 1.01, 1e-12);
    EXPECT_NEAR(t.back(), 1.5, 1e-12);
    options.t_end_s = 0.5; // before the state's time
    try {
        simulateFrom(model, initial, options);
        FAIL() << "an end before the start was accepted";
    } catch (const InvalidParameterError& e) {
        EXPECT_STREQ(e.what(), "simulation: t_end = 0.5 s is not allowed; it must be after the "
                               "initial state's time 1 s");
    }
}

} // namespace
} // namespace musclesim
