// Two muscles on opposite sides of the elbow: the study's biceps and a triceps-like extensor with
// the same muscle parameters, its path running behind the joint (origin on the back of the
// humerus, insertion on the olecranon, proximal of the elbow on the forearm). Their moment arms
// have opposite signs and are −dL/dq; with gravity off and both at the same activation the arm
// settles where their moments cancel, found independently from the muscles' static equilibria.

#include "musclesim/io/OsimReader.h"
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

const std::string kModelFile = std::string(MUSCLESIM_MODELS_DIR) + "/flexor_extensor_arm.osim";

void expectOppositeMomentArmsEqualToMinusTheLengthSlope(const BuiltModel& model) {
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

TEST(FlexorExtensor, MomentArmsHaveOppositeSignsAndAreMinusThePathLengthSlope) {
    expectOppositeMomentArmsEqualToMinusTheLengthSlope(BuiltModel(flexorAndExtensor(0.3)));
    // The model in models/: the study's biceps and a triceps with OpenSim arm26's TRIlong fibers.
    expectOppositeMomentArmsEqualToMinusTheLengthSlope(BuiltModel(io::readOsimFile(kModelFile)));
}

/// The elbow angle [rad] of `t` at the sample nearest `time_s`.
double angleAt(const Trajectory& t, double time_s) {
    const auto times = t.getColumn("time");
    const auto angles = t.getColumn("elbow_angle");
    std::size_t best = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (std::fabs(times[i] - time_s) < std::fabs(times[best] - time_s)) {
            best = i;
        }
    }
    return angles[best];
}

TEST(FlexorExtensor, TheModelFileFlexesExtendsAndStaysInItsRange) {
    const ModelSpec spec = io::readOsimFile(kModelFile);
    ASSERT_EQ(spec.coordinate_limits.size(), 1u);
    const double lower_rad = spec.coordinate_limits[0].parameters.lower_limit * SimTK::Pi / 180;
    const double upper_rad = spec.coordinate_limits[0].parameters.upper_limit * SimTK::Pi / 180;
    SimulationOptions options;
    options.integrator = IntegratorKind::BogackiShampineRosenbrock;
    options.accuracy = 1e-7;
    const SimulationResult result = simulate(BuiltModel(spec), options);
    ASSERT_TRUE(result.completed) << result.failure_message;
    const Trajectory& t = result.trajectory;
    const auto angles = t.getColumn("elbow_angle");
    const double deg = SimTK::Pi / 180;
    // Biceps held at 0.3: the forearm sinks from 90° to a hold near 68° (measured 68.3°).
    EXPECT_NEAR(angleAt(t, 2.0) / deg, 68.3, 3.0);
    // Biceps fully excited (2.2-6 s): flexion beyond 100° (measured 103-114°), never into the
    // upper limit's stiff region.
    EXPECT_GT(angleAt(t, 4.0) / deg, 100.0);
    // Triceps alone (6.2-8 s): extension until the lower limit holds the arm at it (measured
    // 9.6° at 10 s, 0.4° inside it; bound 2°); the swing into it goes at most 10° past it
    // (measured 6.7°, 3.3° past: the limit's 20 N·m/° stiffness stops it).
    EXPECT_NEAR(angles.back(), lower_rad, 2.0 * deg);
    const double lowest = *std::min_element(angles.begin(), angles.end());
    const double highest = *std::max_element(angles.begin(), angles.end());
    std::cout << "[ measured ] " << lowest / deg << "° to " << highest / deg << "°, final "
              << angles.back() / deg << "°\n";
    EXPECT_GT(lowest, lower_rad - 10.0 * deg);
    EXPECT_LT(highest, upper_rad);
}

/// The net muscle moment [N·m] about the elbow at angle q with both fibers in static
/// equilibrium at activation a: Σ r_i T_i, from each muscle's own equilibrium solve.
double staticMoment(const BuiltModel& model, double q, double a) {
    const SimTK::State state = atAngle(model, q);
    double moment = 0.0;
    for (const MuscleForce& muscle : model.getMuscles()) {
        const double length = muscle.getPath().calcLength(state);
        const double tension = muscle.getMuscle().calcEquilibrium(a, length, 0.0).tendon_force_N;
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
