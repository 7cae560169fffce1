#pragma once
/** @file
Writing a simulation's trajectory as the table its file name asks for: `.sto` (OpenSim's labels
and format) or `.csv` (short names), atomically. A run that stopped early says so in the file: a
`musclesim_incomplete` header line in a `.sto`, a sidecar `<file>.error` beside a `.csv`; a
complete run removes a stale sidecar.
*/

#include "musclesim/simulation/Simulation.h"

#include <string>
#include <utility>
#include <vector>

namespace musclesim::io {

/// Throws std::invalid_argument unless `path` ends in .sto or .csv, and unless its folder exists
/// (so a long run does not end in an unwritable path). `option` names where the path came from
/// in the message (e.g. "--out").
void requireWritableTablePath(const std::string& path, const std::string& option);

/// Writes `result.trajectory` to `path` (.sto or .csv; any other extension throws
/// std::invalid_argument). `name` is the .sto's first header line; `provenance` goes into the
/// .sto's header as key=value lines (what produced it).
void writeResultTable(const SimulationResult& result, const std::string& path,
                      const std::string& name,
                      const std::vector<std::pair<std::string, std::string>>& provenance = {});

} // namespace musclesim::io
