#pragma once
// Upgrading an OpenSim 2.x-3.x model document (Version 20000 to 39999) in memory to the 4.x
// structure, as OpenSim 4.5.2 upgrades one when it loads it (each class's updateFromXMLNode):
// the ground body into <Ground>, the joints out of their child bodies into a <JointSet> with
// offset frames, coordinate sets into coordinate lists, the six inertia elements into one,
// isDisabled into appliesForce, path points' bodies into frame sockets, the muscles' min_control 0
// and max_control 1 removed, old type names renamed; elements OpenSim 4.5.2 ignores are removed.
// What is not implemented is refused with the file and line. Internal to the io library.

#include <tinyxml2.h>

#include <string>
#include <vector>

namespace musclesim::io::detail {

/// The oldest document version musclesim upgrades (OpenSim 2.0).
inline constexpr int kOldestUpgradedVersion = 20000;
/// The version an upgraded document carries: what OpenSim 4.5.2 writes.
inline constexpr int kUpgradedVersion = 40600;

/// Upgrades `model` (the <Model> of a document of `version`) in place and sets the document's
/// version to kUpgradedVersion. Returns what it removed that OpenSim ignores too (one line each,
/// for the log). Throws OsimError naming `source_name` and the line of what it cannot upgrade.
std::vector<std::string> upgradeOpenSim3Model(tinyxml2::XMLElement* root,
                                              tinyxml2::XMLElement* model, int version,
                                              const std::string& source_name);

} // namespace musclesim::io::detail
