#include "musclesim/model/ModelSpec.h"

#include "musclesim/base/ParameterError.h"

#include <algorithm>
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

/// A muscle's reflexes: each has a law, reads an existing pin coordinate if any, and the muscle
/// has activation dynamics (with activation equal to the excitation, a reflex reading the
/// muscle's own fiber would define the activation by itself).
void validateReflexes(const MuscleSpec& m, const std::string& element,
                      const std::vector<PinJointSpec>& joints) {
    for (const ReflexSpec& reflex : m.reflexes) {
        const std::string what = "reflex '" + reflex.name + "'";
        if (!reflex.law) {
            fail(element, what + " has no law");
        }
        if (!(reflex.delay_s >= 0.0) || !std::isfinite(reflex.delay_s)) {
            fail(element, what + ": delay = " + formatNumber(reflex.delay_s) +
                              " s; allowed: a finite delay >= 0 s");
        }
        if (!(reflex.lag_s >= 0.0) || !std::isfinite(reflex.lag_s)) {
            fail(element, what + ": lag = " + formatNumber(reflex.lag_s) +
                              " s; allowed: a finite time constant >= 0 s");
        }
        if (reflex.law->readsInput(ReflexInput::TendonForceRate) &&
            m.parameters.ignore_tendon_compliance) {
            fail(element, what + " reads the tendon force rate, which a rigid tendon does not "
                                 "have (ignore_tendon_compliance is true)");
        }
        const std::string& coordinate = reflex.law->getCoordinate();
        if (!coordinate.empty() &&
            std::none_of(joints.begin(), joints.end(),
                         [&](const PinJointSpec& j) { return j.coordinate_name == coordinate; })) {
            fail(element, what + " reads coordinate '" + coordinate +
                              "', which is not the coordinate of any pin joint");
        }
        if (m.parameters.ignore_activation_dynamics) {
            fail(element, what + " needs activation dynamics; with ignore_activation_dynamics "
                                 "the activation is the excitation the reflex would change");
        }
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
        if (j.locked && j.prescribed_angle) {
            fail(element, "coordinate '" + j.coordinate_name +
                              "' is locked and has a prescribed angle; it can have only one");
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
        validateReflexes(m, element, joints);
    }
    for (const CoordinateLimitSpec& limit : coordinate_limits) {
        const std::string element = "coordinate limit '" + limit.name + "'";
        const bool known = std::any_of(joints.begin(), joints.end(), [&](const PinJointSpec& j) {
            return j.coordinate_name == limit.coordinate;
        });
        if (!known) {
            fail(element, "its coordinate '" + limit.coordinate +
                              "' is not the coordinate of any pin joint");
        }
        try {
            CoordinateLimit check(limit.name, limit.parameters);
        } catch (const InvalidParameterError& e) {
            fail(element, e.what());
        }
    }
}

void ModelSpec::setEveryExcitation(const std::shared_ptr<const ExcitationSource>& excitation) {
    for (MuscleSpec& muscle : muscles) {
        muscle.excitation = excitation;
    }
}

const char* toString(ExcitationClamp clamp) {
    switch (clamp) {
    case ExcitationClamp::None:
        return "none";
    case ExcitationClamp::ZeroToOne:
        return "unit";
    case ExcitationClamp::ControlRange:
        return "controls";
    }
    return "none";
}

ExcitationClamp parseExcitationClamp(const std::string& name) {
    for (ExcitationClamp c :
         {ExcitationClamp::None, ExcitationClamp::ZeroToOne, ExcitationClamp::ControlRange}) {
        if (name == toString(c)) {
            return c;
        }
    }
    throw std::invalid_argument("excitation clamp '" + name +
                                "' is not one of none (OpenSim's: no clamp), unit ([0, 1]) or "
                                "controls ([min_control, max_control])");
}

void ModelSpec::setEveryExcitationClamp(ExcitationClamp clamp) {
    for (MuscleSpec& muscle : muscles) {
        muscle.excitation_clamp = clamp;
    }
}

void ModelSpec::setEveryActivationFormulation(ActivationFormulation formulation) {
    for (MuscleSpec& muscle : muscles) {
        muscle.parameters.activation.formulation = formulation;
    }
}

void ModelSpec::relaxEveryMuscle() {
    setEveryExcitation(std::make_shared<const ConstantExcitation>(0.0));
    for (MuscleSpec& muscle : muscles) {
        MillardMuscleParameters& p = muscle.parameters;
        p.default_activation = ActivationDynamics(p.activation).calcSteadyStateActivation(0.0);
    }
}

PinJointSpec& ModelSpec::findUnlockedJoint(const std::string& coordinate,
                                           const std::string& context) {
    PinJointSpec* found = nullptr;
    int matching = 0;
    for (PinJointSpec& joint : joints) {
        if (coordinate.empty() ? !joint.locked : joint.coordinate_name == coordinate) {
            found = found ? found : &joint;
            ++matching;
        }
    }
    if (coordinate.empty() && matching != 1) {
        throw InvalidModelError(context + ": model '" + name + "' has " + std::to_string(matching) +
                                " unlocked coordinates; name the one to move");
    }
    if (!found) {
        std::string known;
        for (const PinJointSpec& joint : joints) {
            known += (known.empty() ? "" : ", ") + joint.coordinate_name;
        }
        throw InvalidModelError(context + ": model '" + name + "' has no coordinate '" +
                                coordinate + "'; it has: " + known);
    }
    if (found->locked) {
        throw InvalidModelError(context + ": coordinate '" + found->coordinate_name +
                                "' is locked; a locked joint cannot be moved (unlock it with "
                                "--set)");
    }
    return *found;
}

} // namespace musclesim
