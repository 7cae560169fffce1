#pragma once
/** @file
The columns a simulation of a BuiltModel records, and how one row is sampled from a State.

For a model with one muscle and one unlocked coordinate the short names and their order are those
of the reference data (data/README.md): time, excitation, activation, <joint>_angle,
<joint>_speed, mtu_length, fiber_length, ..., fiber_force_along_tendon. With several muscles each
muscle's columns are prefixed "<muscle>."; with several unlocked coordinates moment_arm becomes
moment_arm_<joint>. OpenSim labels follow OpenSim's conventions: states
`/jointset/<joint>/<coordinate>/value`, outputs `/forceset/<muscle>|<output>`, path outputs
`/forceset/<muscle>/path|length`.
*/

#include "musclesim/model/BuiltModel.h"
#include "musclesim/model/PinTreeDynamics.h"
#include "musclesim/simulation/Trajectory.h"

namespace musclesim {

/// An empty trajectory with the model's columns.
Trajectory makeTrajectory(const BuiltModel& model);

/// One row for `state` (realized through getSampleStage(model)), in makeTrajectory's column
/// order.
std::vector<double> sampleRow(const BuiltModel& model, const SimTK::State& state);

/// The same row by plain code (model/PinTreeDynamics.h) at `state`'s time and y, which need
/// not be realized: what simulate() samples with when it integrates by plain code.
std::vector<double> sampleRow(const BuiltModel& model, PinTreeDynamics& dynamics,
                              const SimTK::State& state);

/// What a row is made of, however it was computed (from a realized State or by plain code).
struct SampleValues {
    double time_s = 0.0;
    std::vector<double> angles_rad, speeds_radps; ///< per unlocked coordinate, model order
    std::vector<const MuscleSolution*> solutions; ///< per muscle
    std::vector<double> moment_arms_m;            ///< muscle-major: [muscle][coordinate]
    std::vector<double> motion_torques_Nm;        ///< per prescribed unlocked coordinate
};
/// The row of `values`, in makeTrajectory's column order, into `row` (its capacity reused).
void assembleRow(const BuiltModel& model, const SampleValues& values, std::vector<double>& row);

/// Samples a model's rows as sampleRow does, into buffers it keeps: after the first row a
/// sample allocates nothing (a run samples ~1,000 rows; each allocated ~12 small vectors).
class RowSampler {
public:
    /// With `dynamics` (not owned), rows by plain code at an unrealized State; without, from
    /// States realized through getSampleStage(model).
    RowSampler(const BuiltModel& model, PinTreeDynamics* dynamics);
    /// The row at `state`, valid until the next call.
    const std::vector<double>& sample(const SimTK::State& state);

private:
    const BuiltModel& m_model;
    PinTreeDynamics* m_dynamics;
    std::vector<const BuiltCoordinate*> m_coordinates; ///< the unlocked ones
    SampleValues m_values;
    std::vector<double> m_row;
};

/// The stage sampleRow needs `state` realized through: Velocity (the coordinates and moment
/// arms are known there, and sampleRow solves each muscle, which gives its outputs and reflex
/// excitations), or Acceleration when the model has a prescribed unlocked coordinate (its
/// motor torque is a multiplier of the forward dynamics).
SimTK::Stage getSampleStage(const BuiltModel& model);

/// The joint of the first coordinate column ("elbow" for `elbow_angle`), found by its OpenSim
/// label `/jointset/<joint>/<coordinate>/value`, so no muscle output ending in "_angle" is
/// taken for a joint; "" if the trajectory has no coordinate column.
std::string findFirstJointName(const Trajectory& trajectory);
/// Every joint with a coordinate column, in column (model) order.
std::vector<std::string> findJointNames(const Trajectory& trajectory);

/// The columns of one muscle output (a short name such as "fiber_force"), one per muscle in
/// model order: {"fiber_force"} with one muscle, {"biceps.fiber_force", "triceps.fiber_force"}
/// with several. Empty if no muscle has that output.
std::vector<std::string> findMuscleColumns(const Trajectory& trajectory, const std::string& output);

} // namespace musclesim
