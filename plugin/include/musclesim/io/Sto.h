#pragma once
/** @file
OpenSim's .sto format (what OpenSim's STOFileAdapter writes, version 3): header lines, `endheader`,
a tab-separated line of column labels starting with `time`, then one tab-separated row per time.

    musclesim           <- optional table name (a header line without '=')
    inDegrees=no
    nColumns=26
    nRows=1001
    DataType=double
    version=3
    endheader
    time	/jointset/elbow/elbow_coord_0/value	...

The reader accepts what OpenSim writes (with or without the name line and the row and column
counts); the writer produces a file OpenSim and its Python tools read.
*/

#include "musclesim/simulation/Trajectory.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace musclesim::io {

class StoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct StoTable {
    std::string name;                                          ///< "" if the file has none
    std::vector<std::pair<std::string, std::string>> metadata; ///< key=value header lines, in order
    std::vector<std::string> labels;                           ///< "time" first
    std::vector<std::vector<double>> rows;

    /// The value of a header key ("" if absent).
    std::string getMetadata(const std::string& key) const;
    /// Index of a label; throws std::out_of_range naming it if absent.
    std::size_t findColumn(const std::string& label) const;
    std::vector<double> getColumn(const std::string& label) const;
};

/// Reads a .sto file; throws StoError naming the file and line on malformed input.
StoTable readSto(const std::string& path);

/// Writes `trajectory` with its OpenSim labels. `extra_metadata` lines go into the header (after
/// the standard ones). Throws std::runtime_error naming the file if it cannot be written.
void writeSto(const Trajectory& trajectory, const std::string& path, const std::string& name,
              const std::vector<std::pair<std::string, std::string>>& extra_metadata = {});

} // namespace musclesim::io
