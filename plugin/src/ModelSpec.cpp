#include "musclesim/ModelSpec.h"

#include "musclesim/physics/ParameterError.h"

#include <cmath>
#include <set>

namespace musclesim {

namespace {

[[noreturn]] void fail(const std::string& element, const std::string& message) {
    throw InvalidModelError(element + ": " + message);
}

bool isFinite(const Vec3d& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

void validateBody(const BodySpec& b) {
    const std::string element = "body '" + b.name + "'";
    if (!(b.mass_kg > 0.0) || !std::isfinite(b.mass_kg)) {
        fail(element, "mass = " + formatNumber(b.mass_kg) + " kg; allowed: mass > 0 kg");
    }
    if (!isFinite(b.mass_center_m)) {
        fail(element, "mass_center is not finite");
    }
    const auto& I = b.inertia_kgm2;
    for (int k = 0; k < 6; ++k) {
        if (!std::isfinite(I[k])) {
            fail(element, "inertia has a non-finite entry");
        }
    }
    // Principal-axis test of a physical inertia: diagonal entries non-negative and each at most
    // the sum of the other two (the triangle inequality), with a relative slack for rounding.
    const double slack = 1e-12 * (std::abs(I[0]) + std::abs(I[1]) + std::abs(I[2]));
    for (int k = 0; k < 3; ++k) {
        if (I[k] < 0.0) {
            fail(element, "inertia I" + std::string("xyz").substr(k, 1) +
                              std::string("xyz").substr(k, 1) + " = " + formatNumber(I[k]) +
                              " kg m^2; allowed: >= 0");
        }
    }
    if (I[0] > I[1] + I[2] + slack || I[1] > I[0] + I[2] + slack || I[2] > I[0] + I[1] + slack) {
        fail(element, "inertia moments (" + formatNumber(I[0]) + ", " + formatNumber(I[1]) + ", " +
                          formatNumber(I[2]) +
                          ") kg m^2 violate the triangle inequality (each must be at most the sum "
                          "of the other two)");
    }
}

} // namespace

void ModelSpec::validate() const {
    std::set<std::string> body_names{"ground"};
    for (const BodySpec& b : bodies) {
        if (b.name.empty() || !body_names.insert(b.name).second) {
            fail("body '" + b.name + "'", "body names must be non-empty, unique and not 'ground'");
        }
        validateBody(b);
    }
    if (!isFinite(gravity_mps2)) {
        fail("model '" + name + "'", "gravity is not finite");
    }

    // Every body is the child of exactly one joint, and joints form a tree rooted at ground.
    std::set<std::string> moved, joint_names, coordinate_names, reached{"ground"};
    for (const PinJointSpec& j : joints) {
        const std::string element = "joint '" + j.name + "'";
        if (j.name.empty() || !joint_names.insert(j.name).second) {
            fail(element, "joint names must be non-empty and unique");
        }
        if (!body_names.count(j.parent_body)) {
            fail(element, "parent body '" + j.parent_body + "' does not exist");
        }
        if (!body_names.count(j.child_body) || j.child_body == "ground") {
            fail(element, "child body '" + j.child_body + "' does not exist");
        }
        if (!moved.insert(j.child_body).second) {
            fail(element, "body '" + j.child_body + "' is already the child of another joint");
        }
        if (!coordinate_names.insert(j.coordinate_name).second || j.coordinate_name.empty()) {
            fail(element, "coordinate name '" + j.coordinate_name + "' is empty or not unique");
        }
        if (!std::isfinite(j.default_value_rad) || !std::isfinite(j.default_speed_radps)) {
            fail(element, "coordinate default value and speed must be finite");
        }
        if (!isFinite(j.parent_frame.translation_m) || !isFinite(j.parent_frame.orientation_rad) ||
            !isFinite(j.child_frame.translation_m) || !isFinite(j.child_frame.orientation_rad)) {
            fail(element, "offset frames must be finite");
        }
    }
    for (const BodySpec& b : bodies) {
        if (!moved.count(b.name)) {
            fail("body '" + b.name + "'", "no joint connects it (each body needs one pin joint)");
        }
    }
    // Reachability from ground (a parent must be reached before its child: no cycles).
    for (std::size_t pass = 0; pass < joints.size(); ++pass) {
        for (const PinJointSpec& j : joints) {
            if (reached.count(j.parent_body)) {
                reached.insert(j.child_body);
            }
        }
    }
    for (const PinJointSpec& j : joints) {
        if (!reached.count(j.child_body)) {
            fail("joint '" + j.name + "'", "is part of a loop not connected to ground");
        }
    }

    std::set<std::string> muscle_names;
    for (const MuscleSpec& m : muscles) {
        const std::string element = "muscle '" + m.name + "'";
        if (m.name.empty() || !muscle_names.insert(m.name).second) {
            fail(element, "muscle names must be non-empty and unique");
        }
        if (m.path.size() < 2) {
            fail(element, "its path has " + std::to_string(m.path.size()) +
                              " point(s); it needs at least an origin and an insertion");
        }
        for (const PathPointSpec& point : m.path) {
            if (!body_names.count(point.body)) {
                fail(element, "path point '" + point.name + "' is on body '" + point.body +
                                  "', which does not exist");
            }
            if (!isFinite(point.location_m)) {
                fail(element, "path point '" + point.name + "' location is not finite");
            }
        }
        try {
            MillardMuscle check(m.name, m.parameters); // validates and resolves the parameters
        } catch (const InvalidParameterError& e) {
            fail(element, e.what());
        }
    }
}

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
    biceps.path = {{"origin", "humerus", {0, a.humerus_length_m - a.origin_from_shoulder_m, 0}},
                   {"insertion", "radius", {0, a.radius_length_m - a.insertion_from_elbow_m, 0}}};
    biceps.excitation = std::make_shared<StepExcitation>(a.excitation);
    model.muscles.push_back(std::move(biceps));
    return model;
}

} // namespace musclesim
