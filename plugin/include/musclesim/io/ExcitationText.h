#pragma once
/** @file
The one-line excitation forms of the command line and of sweep run files:
`step:T0,T1,U0,U1` (OpenSim's StepFunction: transition start and end times [s], start and end
values) and `constant:U`.
*/

#include "musclesim/physics/Excitation.h"

#include <memory>
#include <string>

namespace musclesim::io {

/// Parses `text`; throws std::invalid_argument starting with "<where> <text>: " and saying which
/// forms are allowed (`where` names the option or file position, e.g. "--excitation"). A
/// parameter out of range throws InvalidParameterError (a non-finite value, t0 == t1).
std::shared_ptr<const ExcitationSource> parseExcitationText(const std::string& text,
                                                            const std::string& where);

} // namespace musclesim::io
