#pragma once
/** @file
OpenSim motion files (`.mot`): the coordinates of a run over time, in the form OpenSim's inverse
kinematics writes and its GUI plays on a model (File > Load Motion): a Storage table with a header
saying `inDegrees=yes`, a `time` column, and one column per coordinate named by the coordinate
(e.g. `elbow_coord_0`), rotations in degrees.
*/

#include "musclesim/simulation/Trajectory.h"

#include <string>

namespace musclesim::io {

/// Writes every coordinate value column of `trajectory` (OpenSim label
/// `/jointset/<joint>/<coordinate>/value`, in rad) to `path` in degrees, atomically. Throws
/// std::invalid_argument if the trajectory has no coordinate, std::runtime_error naming the file
/// if it cannot be written.
void writeMotion(const Trajectory& trajectory, const std::string& path, const std::string& name);

} // namespace musclesim::io
