#pragma once
// What the commands share about a simulation's results: the standard figure (excitation, elbow
// angle, fiber force), and the closing statistics line.

#include "musclesim/io/Plot.h"
#include "musclesim/simulation/Simulation.h"

#include <string>

namespace musclesim::app {

/// The figure of one run: excitation, the first unlocked joint's angle in degrees, fiber force.
io::Figure makeRunFigure(const Trajectory& trajectory, const std::string& title);

/// "10 s simulated in 0.105 s (95x real time): 1669 steps (2085 attempted), 9011 evaluations".
std::string describeStatistics(const SimulationResult& result);

} // namespace musclesim::app
