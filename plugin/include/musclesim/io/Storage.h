#pragma once
/** @file
OpenSim's Storage files, the layout its tools write (version 1): what `opensim-cmd run-tool` leaves
in a forward run's results folder (`<name>_states.sto`, `<name>_controls.sto`,
`<name>_states_degrees.mot`).

    arm26_states
    version=1
    nRows=726
    nColumns=17
    inDegrees=no
    endheader
    time	/jointset/r_shoulder/r_shoulder_elev/value	...
          0.00000000	      0.00000000	...

Every number is printed as C's `%<8+p>.<p>lf` (p decimals, `output_precision`, right-aligned in
8 + p characters), tab-separated, in any locale. A motion file (`.mot`) adds the SIMM header
(`name`, `datacolumns`, `datarows`, `otherdata 1`, `range t0 tf`) before `endheader`. io/Sto.h
reads these files back.
*/

#include <string>
#include <vector>

namespace musclesim::io {

struct StorageTable {
    std::string name;                      ///< the first line
    std::vector<std::string> labels;       ///< "time" first
    std::vector<std::vector<double>> rows; ///< each labels.size() long
    bool in_degrees = false;
};

enum class StorageLayout {
    Storage,    ///< .sto
    SimmMotion, ///< .mot: the SIMM motion header too
};

/// `value` as `%<width>.<precision>lf` prints it, whatever the locale.
std::string formatFixed(double value, int precision, int width);

/// The file's text. Throws std::invalid_argument if a row's length is not the labels', or
/// precision is outside 1..20.
std::string formatStorage(const StorageTable& table, int precision, StorageLayout layout);

/// Writes formatStorage's text to `path` atomically (io/AtomicFile.h).
void writeStorageFile(const StorageTable& table, const std::string& path, int precision,
                      StorageLayout layout);

} // namespace musclesim::io
