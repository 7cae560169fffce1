#pragma once
// What the commands share about a simulation's results: the standard figure (excitation, elbow
// angle, fiber force), the closing statistics line and the integrator a run uses.

#include "musclesim/io/Plot.h"
#include "musclesim/simulation/Simulation.h"

#include <string>

namespace musclesim::app {

/// The figure of one run: excitation, the first unlocked joint's angle in degrees, fiber force.
io::Figure makeRunFigure(const Trajectory& trajectory, const std::string& title);

/// "10 s simulated in 0.015 s (650x real time) by bs23-rosw at tolerance 1.6e-07: 1032 steps
/// (1145 attempted), 4719 derivative evaluations".
std::string describeStatistics(const SimulationResult& result);

/// What runs for the requested integrator and accuracy: "auto (bs23-rosw at tolerance 1.6e-07)
/// at accuracy 1e-05".
std::string describeIntegratorChoice(IntegratorKind integrator, double accuracy);

} // namespace musclesim::app
