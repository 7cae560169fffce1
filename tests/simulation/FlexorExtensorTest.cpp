// Two muscles on opposite sides of the elbow: the study's biceps and a triceps-like extensor with
// the same muscle parameters, its path running behind the joint (origin on the back of the
// humerus, insertion on the olecranon, proximal of the elbow on the forearm). Their moment arms
// have opposite signs and are −dL/dq; with gravity off and both at the same activation the arm
// settles where their moments cancel, found independently from the muscles' static equilibria.

#include "musclesim/model/ArmModels.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>

namespace musclesim {
namespace {

ModelSpec flexorAndExtensor(double activation) {
    const ArmParameters arm = studyArmParameters();
    ModelSpec spec = makeArmModel(arm);
    MuscleSpec extensor = spec.muscles[0];
    extensor.name = "triceps";
    extensor.path = {{"origin", "humerus", {-0.03, arm.humerus_length_m - 0.05, 0.0}},
                     {"insertion", "radius", {-0.02, arm.radius_length_m + 0.03, 0.0}}};
    spec.muscles.push_back(extensor);
    spec.setEveryExcitation(std::make_shared<ConstantExcitation>(activation));
    for (MuscleSpec& m : spec.muscles) {
        m.parameters.default_activation = activation;
    }
    return spec;
}

SimTK::State atAngle(const BuiltModel& model, double q_rad) {
    SimTK::State state = model.makeInitialState(false);
    model.getCoordinates()[1].body.setOneQ(state, 0, q_rad);
    model.getSystem().realize(state, SimTK::Stage::Position);
    return state;
}

TEST(FlexorExtensor, MomentArmsHaveOppositeSignsAndAreMinusThePathLengthSlope) {
    const BuiltModel model(flexorAndExtensor(0.3));
    const SimTK::MobilizedBody& elbow = model.getCoordinates()[1].body;
    const double h = 1e-6; // rad; central difference error ~h² L''' ~ 1e-14 m
    for (double q : {0.3, 0.9, 1.5707963267948966, 2.2}) {
        const SimTK::State state = atAngle(model, q);
        const double biceps = model.getMuscles()[0].calcMomentArm(state, elbow);
        const double triceps = model.getMuscles()[1].calcMomentArm(state, elbow);
        EXPECT_GT(biceps, 0.0) << q;  // a flexor: the path shortens as the elbow flexes
        EXPECT_LT(triceps, 0.0) << q; // an extensor: it lengthens
        for (std::size_t k = 0; k < 2; ++k) {
            const MusclePath& path = model.getMuscles()[k].getPath();
            const double slope =
                (path.calcLength(atAngle(model, q + h)) - path.calcLength(atAngle(model, q - h))) /
                (2 * h);
            EXPECT_NEAR(model.getMuscles()[k].calcMomentArm(atAngle(model, q), elbow), -slope, 1e-9)
                << k << " at " << q;
        }
    }
}

/// The net muscle moment [N·m] about the elbow at angle q with both fibers in static
/// equilibrium at activation a: Σ r_i T_i, from each muscle's own equilibrium solve.
double staticMoment(const BuiltModel& model, double q, double a) {
    const SimTK::State state = atAngle(model, q);
    double moment = 0.0;
    for (const MuscleForce& muscle : model.getMuscles()) {
        const double length = muscle.getPath().calcLength(state);
        const double tension = muscle.getMuscle().calcInitialEquilibrium(a, length).tendon_force_N;
        moment += muscle.calcMomentArm(state, model.getCoordinates()[1].body) * tension;
    }
    return moment;
}

TEST(FlexorExtensor, EqualActivationsSettleWhereTheMomentsCancel) {
    const double a = 0.3;
    ModelSpec spec = flexorAndExtensor(a);
    spec.gravity_mps2 = {0.0, 0.0, 0.0};
    // Started near the balance: from 90° the net moment (~2 N·m, nothing to oppose it but a
    // weak restoring moment past the balance) swings the arm far beyond it.
    spec.joints[1].default_value_rad = 1.95;
    const BuiltModel model(spec);
    // The independent answer: bisection on the net static moment (positive flexes). It is
    // positive on [0.1, 2.0] rad and changes sign near 2.04 rad: a stable balance.
    double lo = 1.5, hi = 2.3;
    ASSERT_LT(staticMoment(model, lo, a) * staticMoment(model, hi, a), 0.0);
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (staticMoment(model, mid, a) * staticMoment(model, lo, a) > 0.0 ? lo : hi) = mid;
    }
    const double balance_rad = 0.5 * (lo + hi);
    SimulationOptions options;
    options.t_end_s = 20.0;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    options.accuracy = 1e-9;
    const SimulationResult result = simulate(model, options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    const double settled_rad = result.trajectory.getColumn("elbow_angle").back();
    std::cout << std::setprecision(12) << "[ measured ] settles at " << settled_rad
              << " rad, static balance at " << balance_rad << " rad\n";
    EXPECT_NEAR(settled_rad, balance_rad, 1e-4);
}

} // namespace
} // namespace musclesim
