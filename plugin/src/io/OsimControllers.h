#pragma once
// Reading an .osim ControllerSet into each muscle's excitation: PrescribedController (a function
// per actuator and/or a controls file) and ControlSetController (a .sto controls file). Internal
// to the io library.

#include "OsimElement.h"

#include <map>
#include <string>
#include <vector>

namespace musclesim::io::detail {

/// A ControllerSet element (null: none) and the file it is in.
struct ControllerSetSource {
    const tinyxml2::XMLElement* set;
    const OsimContext* context;
};

/// Sets every muscle's excitation from the ControllerSets `sets` (the model's own, then those a
/// tool adds, as OpenSim's forward tool adds its controllers to the model), zero for a muscle
/// no controller drives (OpenSim's default control). `muscles` maps each muscle's name to its
/// element, for messages.
void readControllerSet(const std::vector<ControllerSetSource>& sets,
                       const std::map<std::string, const tinyxml2::XMLElement*>& muscles,
                       ModelSpec& model);

} // namespace musclesim::io::detail
