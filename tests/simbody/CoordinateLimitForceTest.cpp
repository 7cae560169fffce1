// CoordinateLimitForce in a Simbody system: an unactuated forearm swung into its limits keeps its
// energy (the limit's springs included) when the limit has no damping, and only loses energy when
// it has some; the limits keep it in range.

#include "support/UnactuatedArm.h"

#include "musclesim/integrators/BogackiShampineIntegrator.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/physics/CoordinateLimit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace musclesim {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// The forearm swinging at 8 rad/s from 90°, with limits at 70° and 105°.
ModelSpec swingingIntoLimits(double damping) {
    ModelSpec spec = test::unactuatedArm(90.0 * kDeg, 8.0);
    CoordinateLimitSpec limit;
    limit.name = "elbow_limit";
    limit.coordinate = spec.joints[1].coordinate_name;
    limit.parameters = {1.0, 105.0, 2.0, 70.0, damping, 5.0};
    spec.coordinate_limits.push_back(limit);
    return spec;
}

struct Swing {
    double worst_energy_drift_J = 0.0;
    double largest_energy_rise_J = 0.0; // over one 10 ms sample
    double min_angle_deg = 1e9, max_angle_deg = -1e9;
    double energy0_J = 0.0, energy_end_J = 0.0;
};

Swing swing(const ModelSpec& spec) {
    const BuiltModel model(spec);
    const auto& system = model.getSystem();
    BogackiShampineIntegrator integrator(system);
    integrator.setAccuracy(1e-10);
    integrator.initialize(model.makeInitialState(false));
    Swing s;
    s.energy0_J = system.calcEnergy(integrator.getState());
    double previous = s.energy0_J;
    for (int k = 1; k <= 300; ++k) {
        while (integrator.getTime() < 0.01 * k) {
            integrator.step(0.01 * k);
        }
        const double energy = system.calcEnergy(integrator.getState());
        const double angle = model.getCoordinates()[1].body.getOneQ(integrator.getState(), 0);
        s.worst_energy_drift_J = std::max(s.worst_energy_drift_J, std::abs(energy - s.energy0_J));
        s.largest_energy_rise_J = std::max(s.largest_energy_rise_J, energy - previous);
        s.min_angle_deg = std::min(s.min_angle_deg, angle / kDeg);
        s.max_angle_deg = std::max(s.max_angle_deg, angle / kDeg);
        previous = energy;
    }
    s.energy_end_J = previous;
    return s;
}

TEST(CoordinateLimitForce, WithoutDampingTheLimitsSpringsConserveEnergy) {
    const Swing s = swing(swingingIntoLimits(0.0));
    std::cout << "[ measured ] undamped: energy drift " << s.worst_energy_drift_J << " J of "
              << s.energy0_J << " J; angle " << s.min_angle_deg << " to " << s.max_angle_deg
              << " deg\n";
    // It hits both limits (the test is about the springs).
    EXPECT_GT(s.max_angle_deg, 105.0);
    EXPECT_LT(s.min_angle_deg, 70.0);
    // Measured 2.3e-8 J while ~1.6 J of kinetic energy goes into the springs and back; bound
    // ~10x. An energy that omitted the springs, or a spring torque that was not its slope, would
    // drift by a good part of a joule.
    EXPECT_LT(s.worst_energy_drift_J, 2e-7);
}

TEST(CoordinateLimitForce, WhatDampingDissipatesIsWhatTheArmLoses) {
    // Energy balance: E(0) − E(t) = ∫ P_d dt, the damping's power P_d = −τ_d q̇ integrated by the
    // trapezoid rule over 0.25 ms samples.
    const ModelSpec spec = swingingIntoLimits(0.05);
    const CoordinateLimit law(spec.coordinate_limits[0].name, spec.coordinate_limits[0].parameters);
    const BuiltModel model(spec);
    const auto& system = model.getSystem();
    const SimTK::MobilizedBody& elbow = model.getCoordinates()[1].body;
    BogackiShampineIntegrator integrator(system);
    integrator.setAccuracy(1e-10);
    integrator.initialize(model.makeInitialState(false));
    auto dampingPower = [&](const SimTK::State& state) {
        const double q = elbow.getOneQ(state, 0), qdot = elbow.getOneU(state, 0);
        return -(law.calcTorque(q, qdot) - law.calcTorque(q, 0.0)) * qdot;
    };
    const double energy0 = system.calcEnergy(integrator.getState());
    double dissipated = 0.0, previous_power = dampingPower(integrator.getState());
    double worst_imbalance = 0.0;
    const double dt = 0.00025;
    for (int k = 1; k <= 12000; ++k) {
        while (integrator.getTime() < dt * k) {
            integrator.step(dt * k);
        }
        const double power = dampingPower(integrator.getState());
        dissipated += 0.5 * (power + previous_power) * dt;
        previous_power = power;
        const double lost = energy0 - system.calcEnergy(integrator.getState());
        worst_imbalance = std::max(worst_imbalance, std::abs(lost - dissipated));
    }
    std::cout << "[ measured ] damped: dissipated " << dissipated << " J, worst imbalance "
              << worst_imbalance << " J\n";
    EXPECT_GT(dissipated, 1.0);
    // Measured 1.1e-4 J of 2.6 J (the trapezoid rule's error over the impacts; 1.7e-3 J with
    // 1 ms samples, so second order as it should be); bound ~10x. Damping that were not phased
    // in by the steps would mis-state the loss by a good fraction of a joule.
    EXPECT_LT(worst_imbalance, 1e-3);
}

TEST(CoordinateLimitForce, DampingOnlyRemovesEnergy) {
    const Swing s = swing(swingingIntoLimits(0.05));
    std::cout << "[ measured ] damped: energy " << s.energy0_J << " -> " << s.energy_end_J
              << " J, largest rise " << s.largest_energy_rise_J << " J\n";
    EXPECT_LT(s.energy_end_J, s.energy0_J - 1.0);
    // Never gains, to the integrator's error: measured 3.9e-11 J at most over a sample; bound ~10x.
    EXPECT_LT(s.largest_energy_rise_J, 5e-10);
}

} // namespace
} // namespace musclesim
