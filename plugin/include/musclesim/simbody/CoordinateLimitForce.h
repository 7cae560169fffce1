#pragma once
/** @file
OpenSim's CoordinateLimitForce as a Simbody force element: the torque of CoordinateLimit
(physics/CoordinateLimit.h) on one pin's mobility, with its springs' potential energy counted in
the system's energy.
*/

#include "musclesim/physics/CoordinateLimit.h"

#include <Simbody.h>

namespace musclesim {

class CoordinateLimitForce : public SimTK::Force::Custom {
public:
    /// Limits mobility 0 of `body` (a pin: its angle in rad).
    CoordinateLimitForce(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body,
                         const CoordinateLimit& limit);
    CoordinateLimitForce() = default;

    /// The torque [N·m] at this state (Stage::Velocity).
    double calcTorque(const SimTK::State& state) const;
};

} // namespace musclesim
