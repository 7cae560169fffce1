#pragma once
/** @file
Controls files: excitations recorded or optimized elsewhere (OpenSim's CMC, a MATLAB or Python
script), a `.sto` table with a `time` column and one column per actuator, labelled by its
name or path. OpenSim reads them three ways, which disagree beyond the table's times
(docs/EXCITATIONS.md, Controls files); musclesim reproduces each:

| reader | between rows | beyond the last / before the first |
|---|---|---|
| PrescribedController, interpolation_method 0 | the left row's value held | the end values |
| PrescribedController, 1 (its default) | linear | the end values, constant |
| PrescribedController, 3 / 5 | natural cubic / quintic spline | linear / quadratic continuation |
| ControlSetController | linear | linear extrapolation |

The command line's `file:CONTROLS.sto[:METHOD]` reads it as a PrescribedController would.
*/

#include "musclesim/physics/Excitation.h"

#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace musclesim::io {

class ControlsFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Actuator name (a column's label, or the last part of its path) -> its excitation.
using ControlsByActuator = std::map<std::string, std::shared_ptr<const ExcitationSource>>;

/// Where a controls file named `name` is: `name` itself if absolute or present from the working
/// folder (as OpenSim looks for it), else beside the model file `model_path`. Throws
/// ControlsFileError naming both places when neither has it.
std::string resolveControlsFile(const std::string& name, const std::string& model_path);

/// One function per column, as OpenSim's PrescribedController builds them:
/// `interpolation_method` 0 a PiecewiseConstantFunction, 1-7 an interpolating GCVSpline of that
/// degree (2, 4, 6 as 1, 3, 5: half order (method + 1) / 2). Throws ControlsFileError naming the
/// file (and column) for a missing time column, a bad method, too few rows for the degree,
/// non-increasing times or non-finite values.
ControlsByActuator readPrescribedControls(const std::string& path, int interpolation_method);

/// A ControlSetController's controls file as OpenSim reads it: a name containing ".sto" is a
/// table, one ControlLinear per column (linear, with linear extrapolation); any other is a
/// ControlSet .xml (readControlSetFile). A control named "X.excitation" controls actuator X.
ControlsByActuator readControlSetControls(const std::string& path);

/// A ControlSet .xml (`<OpenSimDocument><ControlSet><objects>`, or a bare `<ControlSet>`), what
/// OpenSim's CMC and static optimization write: each `ControlLinear` (its `x_nodes`,
/// `use_steps` and `extrapolate`; OpenSim's node defaults t = 0, value = 0) or `ControlConstant`
/// (`value`) as the function ControlSetController applies. The bounds, `filter_on`, `kp` and
/// `kv` only serve optimizers and are read and not applied, as in OpenSim. Throws
/// ControlsFileError naming the file and line for malformed XML, another control type, a
/// control without nodes or a name, non-increasing node times, or two controls of one actuator.
ControlsByActuator readControlSetFile(const std::string& path);

} // namespace musclesim::io
