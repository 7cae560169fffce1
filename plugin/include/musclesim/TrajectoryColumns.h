#pragma once
/** @file
The columns a simulation of a BuiltModel records, and how one row is sampled from a State.

For a model with one muscle and one unlocked coordinate the short names and their order are those
of the reference data (shared/reference/README.md): time, excitation, activation, <joint>_angle,
<joint>_speed, mtu_length, fiber_length, ..., fiber_force_along_tendon. With several muscles each
muscle's columns are prefixed "<muscle>."; with several unlocked coordinates moment_arm becomes
moment_arm_<joint>. OpenSim labels follow OpenSim's conventions: states
`/jointset/<joint>/<coordinate>/value`, outputs `/forceset/<muscle>|<output>`, path outputs
`/forceset/<muscle>/path|length`.
*/

#include "musclesim/ModelBuilder.h"
#include "musclesim/Trajectory.h"

namespace musclesim {

/// An empty trajectory with the model's columns.
Trajectory makeTrajectory(const BuiltModel& model);

/// One row for `state` (realized to Stage::Acceleration), in makeTrajectory's column order.
std::vector<double> sampleRow(const BuiltModel& model, const SimTK::State& state);

} // namespace musclesim
