#pragma once
// A forward-tool setup file as parsed: its XML (the controllers it adds to the model are read
// from it when the model is read) and the context its messages name. Internal to the io library.

#include "OsimElement.h"

#include <tinyxml2.h>

namespace musclesim::io::detail {

struct ForwardSetupDocument {
    tinyxml2::XMLDocument xml;
    OsimContext context;
    /// The tool's <ControllerSet> (null: none), its relative controls files already resolved
    /// from the setup's folder.
    const tinyxml2::XMLElement* controllers = nullptr;
};

} // namespace musclesim::io::detail
