#include "musclesim/model/ArmModels.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace musclesim {

ArmParameters readmeArmParameters() {
    ArmParameters a{};
    a.humerus_mass_kg = a.radius_mass_kg = 1.0;
    a.humerus_length_m = a.radius_length_m = 1.0;
    a.humerus_mass_center_from_proximal_m = a.radius_mass_center_from_proximal_m = 1.0;
    a.humerus_inertia_kgm2 = a.radius_inertia_kgm2 = 0.0;
    a.origin_from_shoulder_m = 0.2;
    a.insertion_from_elbow_m = 0.3;
    a.max_isometric_force_N = 200.0;
    a.optimal_fiber_length_m = 0.6;
    a.tendon_slack_length_m = 0.55;
    a.pennation_angle_at_optimal_rad = 0.0;
    a.initial_elbow_angle_rad = 0.5 * M_PI;
    a.excitation = {0.5, 3.0, 0.3, 1.0};
    return a;
}

ArmParameters studyArmParameters() {
    ArmParameters a{};
    a.humerus_mass_kg = 1.68;
    a.radius_mass_kg = 1.32;
    a.humerus_length_m = 0.32;
    a.radius_length_m = 0.25;
    a.humerus_mass_center_from_proximal_m = 0.14;
    a.radius_mass_center_from_proximal_m = 0.17;
    a.humerus_inertia_kgm2 = 0.01784;
    a.radius_inertia_kgm2 = 0.01870;
    a.origin_from_shoulder_m = 0.0;
    a.insertion_from_elbow_m = 0.11;
    a.max_isometric_force_N = 109.0;
    a.optimal_fiber_length_m = 0.34;
    a.tendon_slack_length_m = 0.125;
    a.pennation_angle_at_optimal_rad = 0.0;
    a.initial_elbow_angle_rad = 0.5 * M_PI;
    a.excitation = studyExcitation(1);
    return a;
}

StepExcitation::Parameters studyExcitation(int simulation) {
    switch (simulation) {
    case 1:
        return {0.5, 3.0, 0.3, 1.0};
    case 2:
        return {3.0, 7.0, 0.3, 1.0};
    case 3:
        return {1.0, 10.0, 0.5, 1.0};
    }
    throw std::invalid_argument("the study has simulations 1, 2 and 3, not " +
                                std::to_string(simulation));
}

ModelSpec makeArmModel(const ArmParameters& a) {
    ModelSpec model;
    model.name = "bicep_curl";
    // Each body's frame origin is at its distal end; the proximal joint sits at (0, L, 0).
    const double i_h = a.humerus_inertia_kgm2, i_r = a.radius_inertia_kgm2;
    model.bodies.push_back({"humerus",
                            a.humerus_mass_kg,
                            {0, a.humerus_length_m - a.humerus_mass_center_from_proximal_m, 0},
                            {i_h, i_h, i_h, 0, 0, 0}});
    model.bodies.push_back({"radius",
                            a.radius_mass_kg,
                            {0, a.radius_length_m - a.radius_mass_center_from_proximal_m, 0},
                            {i_r, i_r, i_r, 0, 0, 0}});
    PinJointSpec shoulder;
    shoulder.name = "shoulder";
    shoulder.parent_body = "ground";
    shoulder.child_body = "humerus";
    shoulder.child_frame.translation_m = {0, a.humerus_length_m, 0};
    shoulder.coordinate_name = "shoulder_coord_0";
    shoulder.locked = true;
    PinJointSpec elbow;
    elbow.name = "elbow";
    elbow.parent_body = "humerus";
    elbow.child_body = "radius";
    elbow.child_frame.translation_m = {0, a.radius_length_m, 0};
    elbow.coordinate_name = "elbow_coord_0";
    elbow.default_value_rad = a.initial_elbow_angle_rad;
    model.joints = {shoulder, elbow};

    MuscleSpec biceps;
    biceps.name = "biceps";
    biceps.parameters.max_isometric_force = a.max_isometric_force_N;
    biceps.parameters.optimal_fiber_length = a.optimal_fiber_length_m;
    biceps.parameters.tendon_slack_length = a.tendon_slack_length_m;
    biceps.parameters.pennation_angle_at_optimal = a.pennation_angle_at_optimal_rad;
    biceps.path.resize(2);
    biceps.path[0].name = "origin";
    biceps.path[0].body = "humerus";
    biceps.path[0].location_m = {0, a.humerus_length_m - a.origin_from_shoulder_m, 0};
    biceps.path[1].name = "insertion";
    biceps.path[1].body = "radius";
    biceps.path[1].location_m = {0, a.radius_length_m - a.insertion_from_elbow_m, 0};
    biceps.excitation = std::make_shared<StepExcitation>(a.excitation);
    model.muscles.push_back(std::move(biceps));
    return model;
}

} // namespace musclesim
