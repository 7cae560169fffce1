#pragma once
/** @file
Writes a Trajectory as CSV: a header line of column names, then one line per row, every number
in the fewest digits that read back as the same double ("0.3", "1.5707963267948966").
*/

#include "musclesim/simulation/Simulation.h"

#include <string>

namespace musclesim::io {

/// Writes `trajectory` to `path` atomically (AtomicFile.h); throws std::runtime_error naming the
/// file if it cannot.
void writeCsv(const Trajectory& trajectory, const std::string& path);

} // namespace musclesim::io
