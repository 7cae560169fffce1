#pragma once
/** @file
A pin's angle imposed as a function of time (physics/motions/PrescribedAngle.h): a Simbody
Motion::Custom at position level, so q, qdot and qdotdot follow the function exactly and Simbody
computes, at Stage::Acceleration, the generalized force that makes the body follow it
(MobilizedBody::getOneTau: what a motor at the joint applies, muscles and gravity included).
*/

#include "musclesim/physics/motions/PrescribedAngle.h"

#include <Simbody.h>

#include <memory>

namespace musclesim {

/// Makes `pin` follow `angle` (kept alive by the Motion).
void addPrescribedAngleMotion(SimTK::MobilizedBody& pin,
                              std::shared_ptr<const PrescribedAngle> angle);

/// The torque [N·m] that the motion applies about the pin's axis at `state` (realized to
/// Stage::Acceleration), positive in the direction of increasing angle.
double calcPrescribedMotionTorque(const SimTK::MobilizedBody& pin, const SimTK::State& state);

} // namespace musclesim
