#include "musclesim/model/ModelSpec.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/base/PhysicalRange.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <set>
#include <string_view>

namespace musclesim {

const char* toString(ModelElementKind kind) {
    switch (kind) {
    case ModelElementKind::Model:
        return "model";
    case ModelElementKind::Body:
        return "body";
    case ModelElementKind::Joint:
        return "joint";
    case ModelElementKind::Muscle:
        return "muscle";
    case ModelElementKind::CoordinateLimit:
        return "coordinate limit";
    }
    return "element";
}

InvalidModelError::InvalidModelError(ModelElementKind kind, const std::string& element_name,
                                     const std::string& message)
    : std::invalid_argument(std::string(toString(kind)) + " '" + element_name + "': " + message),
      m_kind(kind), m_element_name(element_name) {}

namespace {

[[noreturn]] void fail(ModelElementKind kind, const std::string& name, const std::string& message) {
    throw InvalidModelError(kind, name, message);
}

bool isFinite(const Vec3d& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

/// "" when each component of `v` is within `range`, else why not: "<what> = (x, y, z) <unit>
/// is out of range; allowed: each component <range>".
std::string outOfRange(const PhysicalRange& range, const std::string& what, const Vec3d& v) {
    if (isWithin(range, v[0]) && isWithin(range, v[1]) && isWithin(range, v[2])) {
        return "";
    }
    return what + " = (" + formatNumber(v[0]) + ", " + formatNumber(v[1]) + ", " +
           formatNumber(v[2]) + ") " + range.unit + " is out of range; allowed: each component " +
           describe(range);
}

/// The same for one number.
std::string outOfRange(const PhysicalRange& range, const std::string& what, double value) {
    if (isWithin(range, value)) {
        return "";
    }
    return what + " = " + formatNumber(value) + " " + range.unit +
           " is out of range; allowed: " + describe(range);
}

/// "" when `name` can be written in every format musclesim writes, else why not. A name becomes a
/// column of a CSV header, of an .sto's tab-separated labels (OpenSim's /forceset/NAME|output),
/// of a sweep's summary: a character that separates those, or that OpenSim refuses in a
/// component's name, would break the file.
std::string unwritableNameProblem(const std::string& what, const std::string& name) {
    static constexpr const char* kSeparators = ",\"|/\\*+";
    for (const char c : name) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f ||
            std::string_view(kSeparators).find(c) != std::string_view::npos) {
            const std::string shown = byte < 0x20 || byte == 0x7f ? "a control character (code " +
                                                                        std::to_string(byte) + ")"
                                                                  : "'" + std::string(1, c) + "'";
            return what + " has " + shown +
                   ", which the tables' headers cannot carry; allowed: any character but , \" | / "
                   "\\ * + and control characters (tab, newline)";
        }
    }
    return "";
}

/// Fails with the first of `problems` that is not empty.
template <typename Fail>
void failOnFirst(const Fail& failElement, std::initializer_list<std::string> problems) {
    for (const std::string& problem : problems) {
        if (!problem.empty()) {
            failElement(problem);
        }
    }
}

void validateBody(const BodySpec& b) {
    const auto failBody = [&](const std::string& message) {
        fail(ModelElementKind::Body, b.name, message);
    };
    if (!(b.mass_kg > 0.0) || !std::isfinite(b.mass_kg)) {
        failBody("mass = " + formatNumber(b.mass_kg) + " kg; allowed: mass > 0 kg");
    }
    if (!isFinite(b.mass_center_m)) {
        failBody("mass_center is not finite");
    }
    const auto& I = b.inertia_kgm2;
    for (int k = 0; k < 6; ++k) {
        if (!std::isfinite(I[k])) {
            failBody("inertia has a non-finite entry");
        }
    }
    // Principal-axis test of a physical inertia: diagonal entries non-negative and each at most
    // the sum of the other two (the triangle inequality), with a relative slack for rounding.
    const double slack = 1e-12 * (std::abs(I[0]) + std::abs(I[1]) + std::abs(I[2]));
    for (int k = 0; k < 3; ++k) {
        if (I[k] < 0.0) {
            failBody("inertia I" + std::string("xyz").substr(k, 1) +
                     std::string("xyz").substr(k, 1) + " = " + formatNumber(I[k]) +
                     " kg m^2; allowed: >= 0");
        }
    }
    if (I[0] > I[1] + I[2] + slack || I[1] > I[0] + I[2] + slack || I[2] > I[0] + I[1] + slack) {
        failBody("inertia moments (" + formatNumber(I[0]) + ", " + formatNumber(I[1]) + ", " +
                 formatNumber(I[2]) +
                 ") kg m^2 violate the triangle inequality (each must be at most the sum of the "
                 "other two)");
    }
    for (int k = 0; k < 6; ++k) {
        failOnFirst(failBody, {outOfRange(kInertiaRange, "inertia entry " + std::to_string(k + 1),
                                          std::abs(I[k]))});
    }
    failOnFirst(failBody, {outOfRange(kBodyMassRange, "mass", b.mass_kg),
                           outOfRange(kPositionRange, "mass_center", b.mass_center_m)});
}

/// Names non-empty, unique and not 'ground'; each body physical. Returns the bodies' names with
/// "ground".
std::set<std::string> validateBodies(const std::vector<BodySpec>& bodies) {
    std::set<std::string> body_names{"ground"};
    for (const BodySpec& b : bodies) {
        if (b.name.empty() || !body_names.insert(b.name).second) {
            fail(ModelElementKind::Body, b.name,
                 "body names must be non-empty, unique and not 'ground'");
        }
        failOnFirst([&](const std::string& p) { fail(ModelElementKind::Body, b.name, p); },
                    {unwritableNameProblem("its name", b.name)});
        validateBody(b);
    }
    return body_names;
}

void validateJoint(const PinJointSpec& j, const std::set<std::string>& body_names,
                   std::set<std::string>& joint_names, std::set<std::string>& coordinate_names,
                   std::set<std::string>& moved) {
    const auto failJoint = [&](const std::string& message) {
        fail(ModelElementKind::Joint, j.name, message);
    };
    if (j.name.empty() || !joint_names.insert(j.name).second) {
        failJoint("joint names must be non-empty and unique");
    }
    failOnFirst(failJoint, {unwritableNameProblem("its name", j.name),
                            unwritableNameProblem("its coordinate's name", j.coordinate_name)});
    if (!body_names.count(j.parent_body)) {
        failJoint("parent body '" + j.parent_body + "' does not exist");
    }
    if (!body_names.count(j.child_body) || j.child_body == "ground") {
        failJoint("child body '" + j.child_body + "' does not exist");
    }
    if (!moved.insert(j.child_body).second) {
        failJoint("body '" + j.child_body + "' is already the child of another joint");
    }
    if (!coordinate_names.insert(j.coordinate_name).second || j.coordinate_name.empty()) {
        failJoint("coordinate name '" + j.coordinate_name + "' is empty or not unique");
    }
    if (!std::isfinite(j.default_value_rad) || !std::isfinite(j.default_speed_radps)) {
        failJoint("coordinate default value and speed must be finite");
    }
    if (j.locked && j.prescribed_angle) {
        failJoint("coordinate '" + j.coordinate_name +
                  "' is locked and has a prescribed angle; it can have only one");
    }
    if (!isFinite(j.parent_frame.translation_m) || !isFinite(j.parent_frame.orientation_rad) ||
        !isFinite(j.child_frame.translation_m) || !isFinite(j.child_frame.orientation_rad)) {
        failJoint("offset frames must be finite");
    }
    failOnFirst(
        failJoint,
        {outOfRange(kAngleRange, j.coordinate_name + ".default_value", j.default_value_rad),
         outOfRange(kAngularSpeedRange, j.coordinate_name + ".default_speed_value",
                    j.default_speed_radps),
         outOfRange(kPositionRange, "parent_frame.translation", j.parent_frame.translation_m),
         outOfRange(kAngleRange, "parent_frame.orientation", j.parent_frame.orientation_rad),
         outOfRange(kPositionRange, "child_frame.translation", j.child_frame.translation_m),
         outOfRange(kAngleRange, "child_frame.orientation", j.child_frame.orientation_rad)});
    if (j.isFunctionBased()) {
        if (j.spatial_transform.size() != 6) {
            failJoint("its spatial transform has " + std::to_string(j.spatial_transform.size()) +
                      " axes; a CustomJoint's has six (rotation1-3, translation1-3)");
        }
        bool moves = false;
        for (const TransformAxisSpec& axis : j.spatial_transform) {
            const double norm =
                std::sqrt(axis.axis[0] * axis.axis[0] + axis.axis[1] * axis.axis[1] +
                          axis.axis[2] * axis.axis[2]);
            if (!isFinite(axis.axis) || !(norm >= 1e-6 && norm <= 1e6) || !axis.function) {
                failJoint("a spatial-transform axis needs a finite direction and a function");
            }
            moves = moves || axis.of_coordinate;
        }
        if (!moves) {
            failJoint("its spatial transform moves no coordinate");
        }
    }
    // The axis is normalized where the pin is built; it needs a direction to normalize.
    const double axis_norm =
        std::sqrt(j.axis[0] * j.axis[0] + j.axis[1] * j.axis[1] + j.axis[2] * j.axis[2]);
    if (!isFinite(j.axis) || !(axis_norm >= 1e-6 && axis_norm <= 1e6)) {
        failJoint("its rotation axis (" + formatNumber(j.axis[0]) + " " + formatNumber(j.axis[1]) +
                  " " + formatNumber(j.axis[2]) +
                  ") has no direction; allowed: a finite axis of length 1e-6 to 1e6");
    }
}

/// Every body is the child of exactly one joint, and the joints form a tree rooted at ground.
void validateJointTree(const std::vector<BodySpec>& bodies, const std::vector<PinJointSpec>& joints,
                       const std::set<std::string>& body_names) {
    std::set<std::string> moved, joint_names, coordinate_names, reached{"ground"};
    for (const PinJointSpec& j : joints) {
        validateJoint(j, body_names, joint_names, coordinate_names, moved);
    }
    for (const BodySpec& b : bodies) {
        if (!moved.count(b.name)) {
            fail(ModelElementKind::Body, b.name,
                 "no joint connects it (each body needs one pin joint)");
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
            fail(ModelElementKind::Joint, j.name, "is part of a loop not connected to ground");
        }
    }
}

bool isPinCoordinate(const std::string& coordinate, const std::vector<PinJointSpec>& joints) {
    return std::any_of(joints.begin(), joints.end(),
                       [&](const PinJointSpec& j) { return j.coordinate_name == coordinate; });
}

/// A muscle's reflexes: each has a law, reads an existing pin coordinate if any, and the muscle
/// has activation dynamics (with activation equal to the excitation, a reflex reading the
/// muscle's own fiber would define the activation by itself).
void validateReflexes(const MuscleSpec& m, const std::vector<PinJointSpec>& joints) {
    std::set<std::string> names;
    for (const ReflexSpec& reflex : m.reflexes) {
        const auto failReflex = [&](const std::string& message) {
            fail(ModelElementKind::Muscle, m.name, "reflex '" + reflex.name + "'" + message);
        };
        failOnFirst(failReflex, {unwritableNameProblem(": its name", reflex.name)});
        if (!names.insert(reflex.name).second) {
            failReflex(" is the name of another of its reflexes; each needs its own (its outputs "
                       "are named after it)");
        }
        if (!reflex.law) {
            failReflex(" has no law");
        }
        if (!(reflex.delay_s >= 0.0) || !std::isfinite(reflex.delay_s)) {
            failReflex(": delay = " + formatNumber(reflex.delay_s) +
                       " s; allowed: a finite delay >= 0 s");
        }
        if (!(reflex.lag_s >= 0.0) || !std::isfinite(reflex.lag_s)) {
            failReflex(": lag = " + formatNumber(reflex.lag_s) +
                       " s; allowed: a finite time constant >= 0 s");
        }
        // 0 means none; any other must be one a nerve or a filter can have.
        if (reflex.delay_s != 0.0 && !isWithin(kDelayRange, reflex.delay_s)) {
            failReflex(": delay = " + formatNumber(reflex.delay_s) + " s; allowed: 0 (none) or " +
                       describe(kDelayRange));
        }
        if (reflex.lag_s != 0.0 && !isWithin(kTimeConstantRange, reflex.lag_s)) {
            failReflex(": lag = " + formatNumber(reflex.lag_s) + " s; allowed: 0 (none) or " +
                       describe(kTimeConstantRange));
        }
        if (reflex.law->readsInput(ReflexInput::TendonForceRate) && m.hasRigidTendon()) {
            failReflex(" reads the tendon force rate, which a rigid tendon does not have "
                       "(ignore_tendon_compliance is true)");
        }
        const std::string& coordinate = reflex.law->getCoordinate();
        if (!coordinate.empty() && !isPinCoordinate(coordinate, joints)) {
            failReflex(" reads coordinate '" + coordinate +
                       "', which is not the coordinate of any pin joint");
        }
        if (m.ignoresActivationDynamics()) {
            failReflex(" needs activation dynamics; with ignore_activation_dynamics the "
                       "activation is the excitation the reflex would change");
        }
    }
}

/// Names unique, a path of two or more points on existing bodies, parameters in range (as the
/// muscle's constructor checks them) and reflexes that can run.
void validateMuscles(const std::vector<MuscleSpec>& muscles,
                     const std::vector<PinJointSpec>& joints,
                     const std::set<std::string>& body_names) {
    std::set<std::string> muscle_names;
    for (const MuscleSpec& m : muscles) {
        const auto failMuscle = [&](const std::string& message) {
            fail(ModelElementKind::Muscle, m.name, message);
        };
        if (m.name.empty() || !muscle_names.insert(m.name).second) {
            failMuscle("muscle names must be non-empty and unique");
        }
        failOnFirst(failMuscle, {unwritableNameProblem("its name", m.name)});
        const auto fixed = std::count_if(m.path.begin(), m.path.end(), [](const PathPointSpec& p) {
            return p.condition_coordinate.empty();
        });
        if (m.path.size() < 2) {
            failMuscle("its path has " + std::to_string(m.path.size()) +
                       " point(s); it needs at least an origin and an insertion");
        }
        if (fixed < 2) {
            failMuscle("its path has " + std::to_string(fixed) +
                       " point(s) that are not conditional; it needs at least an origin and an "
                       "insertion that are always on it");
        }
        for (const PathPointSpec& point : m.path) {
            if (!body_names.count(point.body)) {
                failMuscle("path point '" + point.name + "' is on body '" + point.body +
                           "', which does not exist");
            }
            if (!isFinite(point.location_m)) {
                failMuscle("path point '" + point.name + "' location is not finite");
            }
            failOnFirst(failMuscle,
                        {outOfRange(kPositionRange, "path point '" + point.name + "' location",
                                    point.location_m)});
            if (point.isMoving()) {
                if (!isPinCoordinate(point.moving_coordinate, joints)) {
                    failMuscle("moving path point '" + point.name + "' follows coordinate '" +
                               point.moving_coordinate +
                               "', which is not the coordinate of any pin joint");
                }
                for (const PinJointSpec& j : joints) {
                    if (j.coordinate_name == point.moving_coordinate &&
                        !(std::isfinite(j.range_min_rad) && std::isfinite(j.range_max_rad) &&
                          j.range_min_rad <= j.range_max_rad)) {
                        failMuscle("moving path point '" + point.name + "' follows '" +
                                   j.coordinate_name + "', whose range " +
                                   formatNumber(j.range_min_rad) + " to " +
                                   formatNumber(j.range_max_rad) +
                                   " rad clamps its argument; allowed: finite, minimum at most "
                                   "maximum");
                    }
                }
                for (const auto& f : point.moving_location) {
                    if (!f) {
                        failMuscle("moving path point '" + point.name +
                                   "' lacks a location function");
                    }
                }
                if (!point.condition_coordinate.empty()) {
                    failMuscle("path point '" + point.name +
                               "' is both moving and conditional (OpenSim has no such point)");
                }
            }
            if (!point.condition_coordinate.empty()) {
                if (!isPinCoordinate(point.condition_coordinate, joints)) {
                    failMuscle("conditional path point '" + point.name + "' reads coordinate '" +
                               point.condition_coordinate +
                               "', which is not the coordinate of any pin joint");
                }
                failOnFirst(failMuscle,
                            {outOfRange(kAngleRange, "path point '" + point.name + "' range",
                                        Vec3d{point.range_min_rad, point.range_max_rad, 0.0})});
                if (!(point.range_min_rad <= point.range_max_rad)) {
                    failMuscle("conditional path point '" + point.name + "' has range " +
                               formatNumber(point.range_min_rad) + " to " +
                               formatNumber(point.range_max_rad) +
                               " rad; allowed: a minimum at most its maximum");
                }
            }
        }
        try {
            m.makeModel(); // validates (and for the Millard muscle resolves) the parameters
        } catch (const InvalidParameterError& e) {
            failMuscle(e.what());
        }
        validateReflexes(m, joints);
    }
}

void validateCoordinateLimits(const std::vector<CoordinateLimitSpec>& limits,
                              const std::vector<PinJointSpec>& joints) {
    for (const CoordinateLimitSpec& limit : limits) {
        failOnFirst(
            [&](const std::string& p) { fail(ModelElementKind::CoordinateLimit, limit.name, p); },
            {unwritableNameProblem("its name", limit.name)});
        if (!isPinCoordinate(limit.coordinate, joints)) {
            fail(ModelElementKind::CoordinateLimit, limit.name,
                 "its coordinate '" + limit.coordinate +
                     "' is not the coordinate of any pin joint");
        }
        try {
            CoordinateLimit check(limit.name, limit.parameters);
        } catch (const InvalidParameterError& e) {
            fail(ModelElementKind::CoordinateLimit, limit.name, e.what());
        }
    }
}

} // namespace

void ModelSpec::validate() const {
    const std::set<std::string> body_names = validateBodies(bodies);
    if (!isFinite(gravity_mps2)) {
        fail(ModelElementKind::Model, name, "gravity is not finite");
    }
    failOnFirst([&](const std::string& problem) { fail(ModelElementKind::Model, name, problem); },
                {outOfRange(kGravityRange, "gravity", gravity_mps2)});
    validateJointTree(bodies, joints, body_names);
    validateMuscles(muscles, joints, body_names);
    validateCoordinateLimits(coordinate_limits, joints);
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
        muscle.activation().formulation = formulation;
    }
}

void ModelSpec::relaxEveryMuscle() {
    setEveryExcitation(std::make_shared<const ConstantExcitation>(0.0));
    for (MuscleSpec& muscle : muscles) {
        muscle.defaultActivation() =
            ActivationDynamics(muscle.activation()).calcSteadyStateActivation(0.0);
    }
}

std::vector<std::string> ModelSpec::holdEveryJointBut(const PinJointSpec& moved) {
    std::vector<std::string> held;
    for (PinJointSpec& joint : joints) {
        if (&joint != &moved && !joint.locked && !joint.prescribed_angle) {
            joint.locked = true;
            joint.default_speed_radps = 0.0;
            held.push_back(joint.coordinate_name);
        }
    }
    return held;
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
