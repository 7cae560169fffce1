#pragma once
// Writing a simulation's results the way the commands share: a table by file extension, the
// standard figure (excitation, elbow angle, fiber force), and the closing statistics line.

#include "musclesim/Simulation.h"
#include "musclesim/io/Plot.h"

#include <string>

namespace musclesim::app {

/// Throws std::invalid_argument unless `path` ends in .sto or .csv.
void requireTableExtension(const std::string& path);

/// Writes `result.trajectory` to `path`: .sto (OpenSim labels) or .csv (short names). Throws
/// std::invalid_argument for any other extension.
void writeTable(const SimulationResult& result, const std::string& path, const std::string& name);

/// The figure of one run: excitation, the first unlocked joint's angle in degrees, fiber force.
io::Figure makeRunFigure(const Trajectory& trajectory, const std::string& title);

/// "10 s simulated in 0.105 s (95x real time): 1669 steps (2085 attempted), 9011 evaluations".
std::string describeStatistics(const SimulationResult& result);

/// The short name of the first coordinate column ("elbow" for elbow_angle), or "".
std::string firstJointName(const Trajectory& trajectory);

} // namespace musclesim::app
