#pragma once
/** @file
OpenSim's CoordinateLimitForce on a rotational coordinate, as plain code: a generalized force that
keeps the coordinate between two limits, as OpenSim documents it. Within the limits it is zero.
Beyond the upper limit q_up a spring of stiffness K_up pushes back, its stiffness phased in from 0
to K_up over the transition width w by Simbody's quintic smooth step (so the force is twice
continuously differentiable, which the integrators prefer); likewise below the lower limit. A
damping term, phased in by the same steps, opposes the speed:

    τ = −K_up S_up(q) (q − q_up) + K_lo S_lo(q) (q_lo − q) − c (S_up(q) + S_lo(q)) q̇

with S_up rising from 0 at q_up to 1 at q_up + w, S_lo falling from 1 at q_lo − w to 0 at q_lo.
OpenSim's properties are in degrees for a rotational coordinate: stiffnesses in N·m per degree,
limits and transition in degrees, damping in N·m per degree/s; this class converts once.
*/

#include "musclesim/physics/Excitation.h"

#include <string>

namespace musclesim {

/// OpenSim's CoordinateLimitForce properties (its names, its units). The values here are only
/// musclesim's starting values: the .osim reader requires every property to be given.
struct CoordinateLimitParameters {
    double upper_stiffness = 1.0; ///< K_up [N·m/deg], >= 0
    double upper_limit = 0.0;     ///< q_up [deg]
    double lower_stiffness = 1.0; ///< K_lo [N·m/deg], >= 0
    double lower_limit = 0.0;     ///< q_lo [deg], <= upper_limit
    double damping = 0.001;       ///< c [N·m/(deg/s)], >= 0
    double transition = 0.1;      ///< w [deg], > 0
};

class CoordinateLimit {
public:
    /// Throws InvalidParameterError naming the property (`name` is the force's, for messages).
    CoordinateLimit(const std::string& name, const CoordinateLimitParameters& parameters);

    /// τ [N·m] at angle q [rad] and speed q̇ [rad/s].
    double calcTorque(double angle_rad, double speed_radps) const;
    /// The springs' potential energy [J] at q [rad]: the integral of their torque, so that
    /// τ_spring = −dE/dq (the damping part dissipates).
    double calcPotentialEnergy(double angle_rad) const;

    const CoordinateLimitParameters& getParameters() const { return m_parameters; }

private:
    CoordinateLimitParameters m_parameters;
    // In radians: stiffnesses [N·m/rad], limits [rad], damping [N·m/(rad/s)].
    double m_upper_stiffness, m_lower_stiffness, m_upper_limit_rad, m_lower_limit_rad, m_damping;
    StepExcitation m_upper_step, m_lower_step; // Simbody's Function::Step in q [rad]
};

} // namespace musclesim
