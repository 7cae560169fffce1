#pragma once
// The six Thelen2003Muscles of OpenSim's arm26 (OpenSim/Tests/shared/arm26.osim in OpenSim's
// sources), as parameters: what the physics tests need without reading a model file.

#include "musclesim/physics/thelen/ThelenMuscle.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace musclesim::test {

struct Arm26Muscle {
    std::string name;
    double max_isometric_force_N;
    double optimal_fiber_length_m;
    double tendon_slack_length_m;
    double pennation_angle_at_optimal_rad;
};

/// In the order of arm26's ForceSet.
inline const std::vector<Arm26Muscle>& arm26Muscles() {
    static const std::vector<Arm26Muscle> muscles = {
        {"TRIlong", 798.52, 0.134, 0.143, 0.20943951}, {"TRIlat", 624.3, 0.1138, 0.098, 0.15707963},
        {"TRImed", 624.3, 0.1138, 0.0908, 0.15707963}, {"BIClong", 624.3, 0.1157, 0.2723, 0.0},
        {"BICshort", 435.56, 0.1321, 0.1923, 0.0},     {"BRA", 987.26, 0.0858, 0.0535, 0.0},
    };
    return muscles;
}

/// arm26's muscle: its own four numbers and the constants all six share.
inline ThelenMuscleParameters arm26Parameters(const Arm26Muscle& m) {
    ThelenMuscleParameters p;
    p.max_isometric_force = m.max_isometric_force_N;
    p.optimal_fiber_length = m.optimal_fiber_length_m;
    p.tendon_slack_length = m.tendon_slack_length_m;
    p.pennation_angle_at_optimal = m.pennation_angle_at_optimal_rad;
    p.max_contraction_velocity = 10.0;
    p.activation.activation_time_constant_s = 0.01;
    p.activation.deactivation_time_constant_s = 0.04;
    p.FmaxTendonStrain = 0.033;
    p.FmaxMuscleStrain = 0.6;
    p.KshapeActive = 0.5;
    p.KshapePassive = 4.0;
    p.force_velocity.Af = 0.3;
    p.force_velocity.Flen = 1.8;
    return p;
}

inline ThelenMuscle arm26Muscle(const std::string& name) {
    for (const Arm26Muscle& m : arm26Muscles()) {
        if (m.name == name) {
            return ThelenMuscle(m.name, arm26Parameters(m));
        }
    }
    throw std::out_of_range("arm26 has no muscle " + name);
}

} // namespace musclesim::test
