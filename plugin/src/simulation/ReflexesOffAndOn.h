#pragma once
// The two runs a virtual clinical test compares (ClinicalStretch, PendulumDrop): the model as given
// and the same model without its reflexes, stepping alike (the passive run takes the step cap a
// delayed reflex imposes on the other), so their difference is what the reflexes do and a reflex
// that never fires leaves the two runs bit for bit equal.

#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Simulation.h"

namespace musclesim::detail {

inline ModelSpec withoutReflexes(ModelSpec spec) {
    for (MuscleSpec& muscle : spec.muscles) {
        muscle.reflexes.clear();
    }
    return spec;
}

struct ReflexesOffAndOn {
    explicit ReflexesOffAndOn(const ModelSpec& spec)
        : with_reflexes(spec), without_reflexes(withoutReflexes(spec)) {}
    /// `options` with the step cap both runs share.
    SimulationOptions stepAlike(SimulationOptions options) const {
        options.max_step_s =
            std::min(options.max_step_s, with_reflexes.getShortestReflexDelay() / 4.0);
        return options;
    }
    BuiltModel with_reflexes;
    BuiltModel without_reflexes;
};

} // namespace musclesim::detail
