#pragma once
/** @file
Reflex sensors: one signal a reflex senses of its muscle (or of a joint), as a Simbody Measure, so
that Simbody's Measure_<double>::Delay can hold its history in the State: the delayed value at
t is the sensor's value at t − d, interpolated linearly in the history of accepted steps (before
the start: the initial value). The history is an auto-update discrete variable committed only
when a step is accepted, so trial and rejected evaluations never enter it and copying a State
copies it (the way Simbody's Measure::Delay keeps its history).

A sensor depends on Stage::Dynamics: it reads the muscle's solution, which depends on the
fiber-length state as well as on q and u.
*/

#include "musclesim/simbody/MuscleForce.h"

#include <Simbody.h>

namespace musclesim {

/// A Measure of `input` (depends on Stage::Dynamics) in `subsystem`, which must be the muscle's
/// GeneralForceSubsystem; `joint` may be an empty handle for the muscle's own signals.
SimTK::Measure_<double> makeReflexSensor(SimTK::Subsystem& subsystem, const MuscleForce& muscle,
                                         ReflexInput input, const SimTK::MobilizedBody& joint);

/// dT/dt [N/s] from a solution: tendon stiffness × tendon velocity, 0 for a rigid tendon.
double calcTendonForceRate(const MuscleOutputs& outputs);

} // namespace musclesim
