#pragma once
// `musclesim forward SETUP.xml`: what `opensim-cmd run-tool SETUP.xml` runs for an OpenSim
// forward-tool setup (io/ForwardTool.h), writing OpenSim's three result files.

#include "Command.h"

#include <optional>
#include <string>
#include <vector>

namespace musclesim::app {

struct ForwardCommandOptions {
    std::string setup_path;
    std::vector<std::string> settings;            ///< --set on the setup's model
    std::optional<std::string> results_directory; ///< instead of the setup's
    std::string integrator = "rk-merson";
    bool allow_missing_states = false;
};

/// Exit codes: 0 success; 1 bad input (nothing written); 3 the integration stopped early (the
/// steps so far are written, as OpenSim writes them).
int runForwardCommand(const ForwardCommandOptions& options);

/// The command as main's dispatcher lists it (Command.h).
extern const Command kForwardCommand;

} // namespace musclesim::app
