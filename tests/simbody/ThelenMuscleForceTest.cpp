// A Thelen2003Muscle as a Simbody force element: MuscleForce with a ThelenMuscle on a forearm
// about a pin elbow. Its states are stored raw, its solution is the physics core's at the path's
// kinematics, its equilibrium reads the path's lengthening speed, and the force it applies is its
// tendon force times the moment arm.

#include "support/Arm26Muscles.h"

#include "musclesim/physics/Excitation.h"
#include "musclesim/simbody/MuscleForce.h"
#include "musclesim/simbody/MusclePath.h"

#include <Simbody.h>
#include <gtest/gtest.h>

#include <cmath>

namespace musclesim {
namespace {

using SimTK::Stage;
using SimTK::State;
using SimTK::Vec3;

/// A forearm on a pin elbow at the origin with arm26's biceps from 0.4 m above the elbow to
/// 0.05 m along the forearm.
struct ThelenArm {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    // 1.5 kg, its mass center 0.18 m below the elbow, 0.02 kg m^2 about it (Simbody takes the
    // inertia about the body origin).
    SimTK::MobilizedBody::Pin forearm{
        matter.updGround(), SimTK::Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(
            1.5, Vec3(0, -0.18, 0),
            SimTK::Inertia(0.02).shiftFromMassCenter(Vec3(0, -0.18, 0), 1.5))),
        SimTK::Transform()};
    MuscleForce biceps{forces, test::arm26Muscle("BIClong"),
                       MusclePath("BIClong/path", {{"origin", matter.Ground(), Vec3(0, 0.4, 0)},
                                                   {"insertion", forearm, Vec3(0, -0.05, 0)}}),
                       ConstantExcitation(0.4)};
    ThelenArm() { system.realizeTopology(); }
};

TEST(ThelenMuscleForce, StatesAreStoredRawAsOpenSimsThelenMuscleStoresThem) {
    ThelenArm arm;
    State state = arm.system.getDefaultState();
    EXPECT_EQ(arm.biceps.getActivation(state), 0.05); // default_activation
    EXPECT_EQ(arm.biceps.getFiberLength(state), 0.1); // default_fiber_length, not l_o
    arm.biceps.setActivation(state, 1.7);
    arm.biceps.setFiberLength(state, -0.01);
    EXPECT_EQ(arm.biceps.getActivation(state), 1.7);
    EXPECT_EQ(arm.biceps.getFiberLength(state), -0.01);
}

TEST(ThelenMuscleForce, TheSolutionIsThePhysicsCoresAtThePathsKinematics) {
    ThelenArm arm;
    State state = arm.system.getDefaultState();
    arm.forearm.setAngle(state, 1.0);
    arm.forearm.setRate(state, -2.0); // extending: the biceps lengthens
    arm.biceps.setActivation(state, 0.3);
    arm.biceps.setFiberLength(state, 0.12);
    arm.system.realize(state, Stage::Dynamics);
    const PathKinematics& path = arm.biceps.getPathKinematics(state);
    ASSERT_GT(path.lengthening_speed_mps, 0.05);
    const ThelenMuscle& muscle = dynamic_cast<const ThelenMuscle&>(arm.biceps.getMuscle());
    const MuscleOutputs expected =
        muscle.calcOutputs({0.3, 0.12, path.length_m, path.lengthening_speed_mps});
    const MuscleOutputs& out = arm.biceps.getOutputs(state);
    EXPECT_EQ(out.tendon_force_N, expected.tendon_force_N);
    EXPECT_EQ(out.fiber_velocity_mps, expected.fiber_velocity_mps);
    // da/dt of the constant excitation 0.4 at activation 0.3: (u - a) / (tau_a (0.5 + 1.5 a)).
    EXPECT_NEAR(arm.biceps.getActivationDerivative(state), (0.4 - 0.3) / (0.01 * (0.5 + 0.45)),
                1e-12);
    // The generalized force on the elbow is moment arm times the tendon force.
    SimTK::Vector_<SimTK::SpatialVec> body_forces(arm.matter.getNumBodies(),
                                                  SimTK::SpatialVec(Vec3(0), Vec3(0)));
    SimTK::Vector_<Vec3> particle_forces;
    SimTK::Vector mobility_forces(state.getNU(), 0.0), tau;
    arm.biceps.calcForceContribution(state, body_forces, particle_forces, mobility_forces);
    arm.matter.multiplyBySystemJacobianTranspose(state, body_forces, tau);
    EXPECT_NEAR(tau[0], arm.biceps.calcMomentArm(state, arm.forearm) * out.tendon_force_N,
                1e-12 * out.tendon_force_N);
}

TEST(ThelenMuscleForce, EquilibrateSolvesTheDynamicEquilibriumAtThePathsSpeed) {
    ThelenArm arm;
    State state = arm.system.getDefaultState();
    arm.forearm.setAngle(state, 1.2);
    arm.forearm.setRate(state, 1.5);
    arm.biceps.setActivation(state, 0.2);
    arm.system.realize(state, Stage::Velocity);
    const PathKinematics path = arm.biceps.getPath().calcKinematics(state);
    const EquilibriumResult r = arm.biceps.equilibrate(state);
    ASSERT_EQ(r.status, EquilibriumResult::Status::Converged);
    const EquilibriumResult expected =
        arm.biceps.getMuscle().calcEquilibrium(0.2, path.length_m, path.lengthening_speed_mps);
    EXPECT_EQ(arm.biceps.getFiberLength(state), expected.fiber_length_m);
    // With the joint moving, the fiber is not at rest: it takes part of the path's speed.
    arm.system.realize(state, Stage::Dynamics);
    const MuscleOutputs& out = arm.biceps.getOutputs(state);
    EXPECT_LT(out.fiber_velocity_mps, 0.0);
    EXPECT_GT(out.fiber_velocity_mps, path.lengthening_speed_mps);
    // and the static equilibrium differs.
    EXPECT_NE(expected.fiber_length_m,
              arm.biceps.getMuscle().calcEquilibrium(0.2, path.length_m, 0.0).fiber_length_m);
}

TEST(ThelenMuscleForce, ASimulatedSecondStaysFiniteAndReachesTheExcitation) {
    ThelenArm arm;
    State state = arm.system.getDefaultState();
    arm.forearm.setAngle(state, 1.0);
    arm.system.realize(state, Stage::Velocity);
    arm.biceps.equilibrate(state);
    SimTK::RungeKuttaMersonIntegrator integrator(arm.system);
    integrator.setAccuracy(1e-8);
    SimTK::TimeStepper stepper(arm.system, integrator);
    stepper.initialize(state);
    stepper.stepTo(1.0);
    const State& end = integrator.getState();
    // Activation settles at the constant excitation within a few time constants (0.01-0.04 s).
    EXPECT_NEAR(arm.biceps.getActivation(end), 0.4, 1e-6);
    EXPECT_TRUE(std::isfinite(arm.forearm.getAngle(end)));
}

} // namespace
} // namespace musclesim
