#pragma once
// What simulate() says when asked for interpolated outputs from an integrator that does not
// offer them.

#include "musclesim/base/ParameterError.h"
#include "musclesim/model/ArmModels.h"
#include "musclesim/model/BuiltModel.h"
#include "musclesim/simulation/Simulation.h"

#include <string>

namespace musclesim::test {

/// The message of the InvalidParameterError for interpolate_outputs with `kind` on the study
/// arm; empty if the request was accepted.
inline std::string interpolationRefusal(IntegratorKind kind) {
    const BuiltModel model(makeArmModel(studyArmParameters()));
    SimulationOptions options;
    options.integrator = kind;
    options.interpolate_outputs = true;
    options.t_end_s = 0.01;
    try {
        simulate(model, options);
    } catch (const InvalidParameterError& e) {
        return e.what();
    }
    return "";
}

} // namespace musclesim::test
