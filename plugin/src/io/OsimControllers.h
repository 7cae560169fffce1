#pragma once
// Reading an .osim ControllerSet into each muscle's excitation: PrescribedController (a function
// per actuator and/or a controls file) and ControlSetController (a .sto controls file). Internal
// to the io library.

#include "OsimElement.h"

#include <map>
#include <string>

namespace musclesim::io::detail {

/// Sets every muscle's excitation from the ControllerSet `set` (null: none), zero for a muscle
/// no controller drives (OpenSim's default control). `muscles` maps each muscle's name to its
/// element, for messages.
void readControllerSet(const tinyxml2::XMLElement* set, const OsimContext& context,
                       const std::map<std::string, const tinyxml2::XMLElement*>& muscles,
                       ModelSpec& model);

} // namespace musclesim::io::detail
