#pragma once
// The study arm without its muscle: a pendulum under gravity, whose energy is conserved and whose
// motion is smooth, for tests of integrators and of what the muscle adds.

#include "musclesim/model/ArmModels.h"

namespace musclesim::test {

/// The study arm with no muscle, the elbow starting at `elbow_angle_rad` [rad] moving at
/// `elbow_speed_radps` [rad/s]; the shoulder stays locked.
inline ModelSpec unactuatedArm(double elbow_angle_rad, double elbow_speed_radps) {
    ModelSpec spec = makeArmModel(studyArmParameters());
    spec.muscles.clear();
    spec.joints[1].default_value_rad = elbow_angle_rad;
    spec.joints[1].default_speed_radps = elbow_speed_radps;
    return spec;
}

} // namespace musclesim::test
