#pragma once
// OpenSim's configuration resolution of the Millard muscle (docs/PHYSICS.md §1.2), done once when
// the muscle is built. Internal to the library.

#include "musclesim/physics/MillardMuscle.h"

namespace musclesim::detail {

struct ResolvedMillardConfiguration {
    MillardMuscleParameters parameters; ///< with OpenSim's resolutions applied
    MillardFormulation formulation;
    std::vector<ConfigurationNote> notes; ///< each change, in the order applied
};

/// Applies §1.3 steps 1-4 to `given`, recording each change as a note. Throws InvalidParameterError
/// for the rules OpenSim enforces there (near-vmax slopes, minimum activation, min_control) and for
/// the base properties' ranges.
ResolvedMillardConfiguration resolveMillardConfiguration(const std::string& muscle_name,
                                                         const MillardMuscleParameters& given);

} // namespace musclesim::detail
