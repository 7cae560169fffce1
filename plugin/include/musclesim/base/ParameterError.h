#pragma once
/** @file
Errors for parameters a user supplied that are outside what the model allows.

Every musclesim component validates its parameters when it is constructed and throws
InvalidParameterError if one is out of range. The message names the component, the parameter (by
its OpenSim property name, so a researcher can find it in an .osim file), the offending value and
the allowed range, e.g.

    ActiveForceLengthCurve: minimum_value = -0.1 is out of range; allowed: minimum_value >= 0
*/

#include "musclesim/base/NumberText.h"

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace musclesim {

/// Thrown when a user-supplied parameter is outside its allowed range.
class InvalidParameterError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// Throws InvalidParameterError with the standard message:
/// "<component>: <parameter> = <value> is out of range; allowed: <allowed>".
[[noreturn]] void throwInvalidParameter(const std::string& component, const std::string& parameter,
                                        double value, const std::string& allowed);

/// Throws the standard InvalidParameterError unless `condition` holds.
inline void requireParameter(bool condition, const char* component, const char* parameter,
                             double value, const std::string& allowed) {
    if (!condition) {
        throwInvalidParameter(component, parameter, value, allowed);
    }
}

/// Throws InvalidParameterError unless all of the named optional parameters are given or none is
/// (OpenSim's rule for the curves' optional stiffness and curviness trio). The message names the
/// given and the missing ones.
void requireAllOrNone(
    const char* component,
    std::initializer_list<std::pair<const char*, const std::optional<double>*>> parameters);

} // namespace musclesim
