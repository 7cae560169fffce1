// MuscleSpec's view of the parameters every muscle type has, whichever type it is.

#include "musclesim/model/ModelSpec.h"

namespace musclesim {

const char* toString(MuscleType type) {
    return type == MuscleType::Thelen2003Muscle ? "Thelen2003Muscle"
                                                : "Millard2012EquilibriumMuscle";
}

std::unique_ptr<MuscleModel> MuscleSpec::makeModel() const {
    if (type == MuscleType::Thelen2003Muscle) {
        return std::make_unique<ThelenMuscle>(name, thelen);
    }
    return std::make_unique<MillardMuscle>(name, parameters);
}

ActivationParameters& MuscleSpec::activation() {
    return type == MuscleType::Thelen2003Muscle ? thelen.activation : parameters.activation;
}

const ActivationParameters& MuscleSpec::activation() const {
    return type == MuscleType::Thelen2003Muscle ? thelen.activation : parameters.activation;
}

double& MuscleSpec::defaultActivation() {
    return type == MuscleType::Thelen2003Muscle ? thelen.default_activation
                                                : parameters.default_activation;
}

double MuscleSpec::minControl() const {
    return type == MuscleType::Thelen2003Muscle ? thelen.min_control : parameters.min_control;
}

double MuscleSpec::maxControl() const {
    return type == MuscleType::Thelen2003Muscle ? thelen.max_control : parameters.max_control;
}

bool MuscleSpec::hasRigidTendon() const {
    return type == MuscleType::Millard2012EquilibriumMuscle && parameters.ignore_tendon_compliance;
}

bool MuscleSpec::ignoresActivationDynamics() const {
    return type == MuscleType::Millard2012EquilibriumMuscle &&
           parameters.ignore_activation_dynamics;
}

} // namespace musclesim
