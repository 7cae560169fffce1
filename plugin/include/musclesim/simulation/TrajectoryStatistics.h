#pragma once
/** @file
Summaries of a Trajectory column: its extremes with the times they occur, and its value at a given
sample time. Used by the study report and by sweeps.
*/

#include "musclesim/simulation/Simulation.h"

#include <string>

namespace musclesim {

struct ColumnExtremes {
    double minimum;
    double minimum_time_s;
    double maximum;
    double maximum_time_s;
};

/// Minimum and maximum of `column` over all rows, each at its first occurrence. Throws
/// std::out_of_range if the column is absent or the trajectory is empty.
ColumnExtremes findExtremes(const Trajectory& trajectory, const std::string& column);

/// The value of `column` at the row whose time is within 1e-9 s of `time_s`. Throws
/// std::out_of_range naming the time if no row was sampled there.
double valueAtTime(const Trajectory& trajectory, const std::string& column, double time_s);

} // namespace musclesim
