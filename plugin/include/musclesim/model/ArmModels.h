#pragma once
/** @file
The two arms musclesim reproduces, as data: OpenSim's README "bicep_curl" arm and the study's
arm (its Tables 1 and 2). Tests, benchmarks and the study command build them from here; the
.osim files in models/ describe the same arms.
*/

#include "musclesim/model/ModelSpec.h"

namespace musclesim {

/// The two-body humerus/radius arm of OpenSim's README and of the study, parameterized as in the
/// reference data (data/README.md): segment lengths, masses, mass centers measured
/// from the proximal end, central inertias, muscle attachments measured from the proximal joint.
struct ArmParameters {
    double humerus_mass_kg, radius_mass_kg;
    double humerus_length_m, radius_length_m;
    double humerus_mass_center_from_proximal_m, radius_mass_center_from_proximal_m;
    double humerus_inertia_kgm2, radius_inertia_kgm2; ///< Ixx = Iyy = Izz about the mass center
    double origin_from_shoulder_m;                    ///< on the humerus
    double insertion_from_elbow_m;                    ///< on the radius
    double max_isometric_force_N;
    double optimal_fiber_length_m;
    double tendon_slack_length_m;
    double pennation_angle_at_optimal_rad;
    double initial_elbow_angle_rad;
    StepExcitation::Parameters excitation;
};

/// OpenSim's README "bicep_curl" arm (1 kg, 1 m segments; 200 N biceps).
ArmParameters readmeArmParameters();
/// The study's arm (its Table 1) with simulation 1's excitation.
ArmParameters studyArmParameters();
/// The study's three step excitations (its Table 2), for simulation 1, 2 or 3.
StepExcitation::Parameters studyExcitation(int simulation);
/// The ModelSpec of an arm: ground, humerus on a locked pin (the shoulder), radius on a pin (the
/// elbow), gravity along -y, the biceps from the humerus to the radius.
ModelSpec makeArmModel(const ArmParameters& arm);

} // namespace musclesim
