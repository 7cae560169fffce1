// A prescribed angle on a pin: the coordinate follows the function exactly, and the torque the
// motion reports is what a motor must apply, checked on a rod swinging in gravity against the
// pendulum's equation τ = (I_c + m r²)·q̈ + m g r cos q, whichever integrator runs it.

#include "musclesim/model/BuiltModel.h"
#include "musclesim/physics/motions/PrescribedAngle.h"
#include "musclesim/simulation/Simulation.h"
#include "musclesim/simulation/TrajectoryColumns.h"

#include <gtest/gtest.h>

#include <cmath>

namespace musclesim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kMass_kg = 2.0, kComDistance_m = 0.3, kInertiaAboutCom_kgm2 = 0.05;
constexpr double kGravity_mps2 = 9.80665;

std::shared_ptr<const RampAndHold> liftTo90Degrees() {
    RampAndHoldParameters p;
    p.from_rad = 0.0;
    p.to_rad = 90.0 * kDeg;
    p.speed_radps = 90.0 * kDeg;
    p.start_s = 0.2;
    p.corner_s = 0.1;
    return std::make_shared<const RampAndHold>(p);
}

/// A rod on a pin at the ground's origin, its mass center on its x axis: at q = 0 horizontal.
ModelSpec rodOnAPin(std::shared_ptr<const PrescribedAngle> angle) {
    ModelSpec spec;
    spec.name = "rod";
    spec.bodies.push_back(
        {"rod", kMass_kg, {kComDistance_m, 0, 0}, {0.01, 0.05, kInertiaAboutCom_kgm2, 0, 0, 0}});
    PinJointSpec pin;
    pin.name = "hinge";
    pin.parent_body = "ground";
    pin.child_body = "rod";
    pin.coordinate_name = "hinge_angle";
    pin.prescribed_angle = std::move(angle);
    spec.joints.push_back(pin);
    return spec;
}

TEST(PrescribedAngleMotion, ItsTorqueColumnMakesSamplesBeRealizedThroughAcceleration) {
    // The motor's torque is a multiplier of the forward dynamics; every other column is known
    // at Velocity once the muscles are solved, where a sample interpolated inside a W step is
    // left otherwise.
    EXPECT_EQ(getSampleStage(BuiltModel(rodOnAPin(liftTo90Degrees()))), SimTK::Stage::Acceleration);
    EXPECT_EQ(getSampleStage(BuiltModel(rodOnAPin(nullptr))), SimTK::Stage::Velocity);
}

TEST(PrescribedAngleMotion, FollowsTheFunctionAndReportsThePendulumsTorque) {
    const auto ramp = liftTo90Degrees();
    const BuiltModel model(rodOnAPin(ramp));
    for (const IntegratorKind integrator :
         {IntegratorKind::RungeKuttaMerson, IntegratorKind::BogackiShampineRosenbrock}) {
        SimulationOptions options;
        options.t_end_s = 1.6;
        options.output_interval_s = 0.005;
        options.integrator = integrator;
        const SimulationResult result = simulate(model, options);
        ASSERT_TRUE(result.completed) << result.failure_message;
        const Trajectory& trajectory = result.trajectory;
        const auto time = trajectory.getColumn("time");
        const auto angle = trajectory.getColumn("hinge_angle");
        const auto speed = trajectory.getColumn("hinge_speed");
        const auto torque = trajectory.getColumn("hinge_motion_torque");
        double largest_torque_Nm = 0.0;
        for (std::size_t r = 0; r < time.size(); ++r) {
            const double t = time[r], q = ramp->calcAngle(t);
            // Simbody sets q and u from the function at every evaluation: rounding only.
            EXPECT_NEAR(angle[r], q, 1e-14) << t;
            EXPECT_NEAR(speed[r], ramp->calcSpeed(t), 1e-14) << t;
            const double expected_Nm =
                (kInertiaAboutCom_kgm2 + kMass_kg * kComDistance_m * kComDistance_m) *
                    ramp->calcAcceleration(t) +
                kMass_kg * kGravity_mps2 * kComDistance_m * std::cos(q);
            // 1e-12 N·m: ~10x the rounding of Simbody's articulated-body recursion at ~6 N·m.
            EXPECT_NEAR(torque[r], expected_Nm, 1e-12) << toString(integrator) << ", t = " << t;
            largest_torque_Nm = std::max(largest_torque_Nm, std::abs(torque[r]));
        }
        EXPECT_GT(largest_torque_Nm, 5.0); // the rod's weight held out horizontally: 5.9 N·m
    }
}

TEST(PrescribedAngleMotion, RefusesACoordinateThatIsAlsoLocked) {
    ModelSpec spec = rodOnAPin(liftTo90Degrees());
    spec.joints[0].locked = true;
    try {
        spec.validate();
        FAIL() << "accepted";
    } catch (const InvalidModelError& e) {
        EXPECT_NE(std::string(e.what()).find("coordinate 'hinge_angle' is locked and has a "
                                             "prescribed angle; it can have only one"),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace musclesim
