#pragma once
/** @file
Reads OpenSim 4.x model files (.osim, XML as OpenSim writes it) into a ModelSpec: the subset that
describes musclesim's class of model.

Read: `Model` (gravity), `BodySet/Body` (mass, mass_center, inertia), `JointSet/PinJoint` (its
offset frames and coordinate: default value and speed, locked),
`ForceSet/Millard2012EquilibriumMuscle` (all its properties, its four curve objects, the
`GeometryPath`'s PathPoints, ConditionalPathPoints and MovingPathPoints),
`ForceSet/CoordinateLimitForce` (joint limits, every property given),
`ControllerSet/PrescribedController` with a function per actuator (StepFunction, Constant,
LinearFunction, PolynomialFunction, Sine, MultiplierFunction, PiecewiseConstantFunction,
PiecewiseLinearFunction, SimmSpline, GCVSpline), naming its actuators by `<socket_actuators>`
(4.x) or `<actuator_list>` (older files), and/or a `controls_file`; and `ControlSetController`
with a `.sto` controls file (io/ControlsFile.h). A property absent from the file takes OpenSim
4.5.2's default.

Ignored (no effect on the dynamics): geometry, appearance, markers, contact geometry without forces,
probes, credits, units, a coordinate's range and `clamped` flag. Anything else is refused with an
OsimError naming the element and the file line, never skipped.

Property settings (`--set COMPONENT.PROPERTY=VALUE`) are applied to the document before it is read:
COMPONENT by name (`biceps`) or by path (`/jointset/elbow/elbow_coord_0`), PROPERTY an OpenSim
property name, nested with dots (`ActiveForceLengthCurve.minimum_value`), VALUE as the .osim writes
it (vectors space-separated). A property absent from the file is created; a name musclesim does not
know is refused like an unknown element.
*/

#include "musclesim/model/ModelSpec.h"
#include "musclesim/physics/Excitation.h"

#include <memory>

#include <stdexcept>
#include <string>
#include <vector>

namespace musclesim::io {

/// A problem in a model file: the message starts with "<file>:<line>: " (or "--set <setting>: "
/// for a value that came from a setting).
class OsimError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// One `COMPONENT.PROPERTY=VALUE` setting.
struct PropertySetting {
    std::string component;                  ///< a name, or a path starting with '/'
    std::vector<std::string> property_path; ///< e.g. {"ActiveForceLengthCurve", "minimum_value"}
    std::string value;                      ///< as written in an .osim file
    std::string text;                       ///< the setting as the user wrote it, for messages
};

/// Parses "COMPONENT.PROPERTY=VALUE"; throws OsimError explaining the expected form otherwise.
PropertySetting parsePropertySetting(const std::string& text);

/// Reads the file at `path`, applying `settings` first. Throws OsimError.
ModelSpec readOsimFile(const std::string& path, const std::vector<PropertySetting>& settings = {});

/// The text of the model file at `path`, as readOsimFile reads it: throws OsimError for a
/// folder, a device or a pipe, or a file it cannot open.
std::string readOsimFileText(const std::string& path);

/// The same from XML text; `source_name` stands for the file in messages.
ModelSpec parseOsimText(const std::string& xml, const std::string& source_name,
                        const std::vector<PropertySetting>& settings = {});

/// The function an OpenSim document holds as its one element (e.g. a `<GCVSpline>` written by
/// OpenSim's Function::print), as an excitation source: every Function type the model reader
/// takes in a PrescribedController. Throws OsimError with the line for what it cannot read.
std::shared_ptr<const ExcitationSource> parseOsimFunctionText(const std::string& xml,
                                                              const std::string& source_name);
std::shared_ptr<const ExcitationSource> readOsimFunctionFile(const std::string& path);

} // namespace musclesim::io
