#include "musclesim/io/OsimReader.h"

#include "OsimControllers.h"
#include "OsimDocument.h"
#include "OsimElement.h"
#include "OsimFunctions.h"
#include "OsimPropertyTable.h"
#include "OsimSettings.h"

#include "musclesim/physics/functions/ClosedFormFunctions.h"

#include "musclesim/base/ParameterError.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <type_traits>
#include <variant>

namespace musclesim::io {

using tinyxml2::XMLElement;

namespace {

using detail::coordinateLimitProperties;
using detail::describe;
using detail::ElementReader;
using detail::lastPathComponent;
using detail::listObjects;
using detail::millardCurveProperties;
using detail::millardCurveTypes;
using detail::millardMuscleProperties;
using detail::OsimContext;
using detail::PropertyRow;

/// A frame a joint refers to: a body (or ground) and the offset of the frame on it.
struct ResolvedFrame {
    std::string body;
    OffsetFrameSpec offset;
};

BodySpec readBody(ElementReader r) {
    BodySpec body;
    body.name = r.name();
    const auto mass = r.number("mass");
    if (!mass) {
        r.fail(r.element(), describe(r.element()) + " has no <mass> (OpenSim always writes it)");
    }
    body.mass_kg = *mass;
    body.mass_center_m = r.vec3("mass_center", {0, 0, 0});
    const auto inertia = r.numbers("inertia", 6, {0, 0, 0, 0, 0, 0});
    for (int k = 0; k < 6; ++k) {
        body.inertia_kgm2[k] = inertia[k];
    }
    r.ignore("components");
    r.finish();
    return body;
}

/// One of a SpatialTransform's six TransformAxis elements, as read.
struct TransformAxisRead {
    const XMLElement* element = nullptr;
    std::vector<std::string> coordinates;
    Vec3d axis{1.0, 0.0, 0.0};
    /// "LinearFunction" with its coefficients, or "Constant" with its value in `coefficients`.
    std::string function = "Constant";
    std::vector<double> coefficients{0.0};
    /// The function itself, any OpenSim function (null: the default Constant 0).
    std::shared_ptr<const ExcitationSource> source;
};

TransformAxisRead readTransformAxis(ElementReader r, const Vec3d& default_axis) {
    TransformAxisRead t;
    t.element = r.element();
    std::istringstream names(r.text("coordinates").value_or(""));
    for (std::string name; names >> name;) {
        t.coordinates.push_back(name);
    }
    t.axis = r.vec3("axis", default_axis);
    for (const XMLElement* f = r.element()->FirstChildElement(); f; f = f->NextSiblingElement()) {
        const std::string type = f->Name();
        if (type == "coordinates" || type == "axis" || type == "function" ||
            detail::isIgnorableTag(type)) {
            continue;
        }
        if (t.source) {
            r.fail(f, describe(r.element()) + " holds two functions");
        }
        r.accept(f);
        t.function = type;
        t.source = readOsimFunction(ElementReader(f, r.context()));
        ElementReader function(f, r.context());
        if (type == "Constant") {
            t.coefficients = {function.number("value", 0.0)};
        } else if (type == "LinearFunction") {
            t.coefficients = function.numberList("coefficients");
        }
    }
    if (const XMLElement* f = r.element()->FirstChildElement("function")) {
        // An explicit empty <function/>: OpenSim makes it the identity of a single coordinate.
        r.accept(f);
        if (f->FirstChildElement()) {
            r.fail(f->FirstChildElement(), "unsupported function " +
                                               describe(f->FirstChildElement()) + " in " +
                                               describe(r.element()));
        }
        t.function = t.coordinates.size() == 1 ? "LinearFunction" : "Constant";
        t.coefficients =
            t.coordinates.size() == 1 ? std::vector<double>{1.0, 0.0} : std::vector<double>{0.0};
        t.source = t.coordinates.size() == 1 ? std::shared_ptr<const ExcitationSource>(
                                                   std::make_shared<LinearFunction>(t.coefficients))
                                             : std::make_shared<ConstantExcitation>(0.0);
    }
    r.finish();
    return t;
}

double crossNorm(const Vec3d& a, const Vec3d& b) {
    const double x = a[1] * b[2] - a[2] * b[1];
    const double y = a[2] * b[0] - a[0] * b[2];
    const double z = a[0] * b[1] - a[1] * b[0];
    return std::sqrt(x * x + y * y + z * z);
}

/// A CustomJoint's SpatialTransform of its one coordinate. A pin (one rotation that is the
/// coordinate itself, LinearFunction 1 q + 0, every other axis Constant 0) sets the joint's axis;
/// any other form of that coordinate (translations, several rotations, other functions) becomes
/// the joint's spatial_transform, built as Simbody's function-based mobilizer. Refuses several
/// coordinates, a transform that moves none, and a function without a second derivative.
void readSpatialTransform(ElementReader r, PinJointSpec& joint_spec) {
    const std::string& joint = joint_spec.name;
    const std::string& coordinate = joint_spec.coordinate_name;
    static const char* const kAxes[] = {"rotation1",    "rotation2",    "rotation3",
                                        "translation1", "translation2", "translation3"};
    static const Vec3d kDefaultAxes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                         {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    TransformAxisRead axes[6];
    for (int k = 0; k < 6; ++k) { // an axis the file leaves out is OpenSim's default
        axes[k].axis = kDefaultAxes[k];
    }
    for (const XMLElement* e = r.element()->FirstChildElement("TransformAxis"); e;
         e = e->NextSiblingElement("TransformAxis")) {
        r.accept(e);
        const std::string name = e->Attribute("name") ? e->Attribute("name") : "";
        int k = 0;
        while (k < 6 && name != kAxes[k]) {
            ++k;
        }
        if (k == 6) {
            r.fail(e, describe(e) + " in " + describe(r.element()) +
                          " is not one of rotation1-3, translation1-3");
        }
        axes[k] = readTransformAxis(ElementReader(e, r.context()), kDefaultAxes[k]);
    }
    r.finish();
    // OpenSim's own check of each triple: no two axes parallel.
    for (int base : {0, 3}) {
        for (int i = base; i < base + 3; ++i) {
            for (int j = i + 1; j < base + 3; ++j) {
                if (crossNorm(axes[i].axis, axes[j].axis) < 1e-5) {
                    r.fail(axes[j].element ? axes[j].element : r.element(),
                           "CustomJoint '" + joint + "': " + kAxes[i] + " and " + kAxes[j] +
                               " are parallel (OpenSim refuses such a SpatialTransform)");
                }
            }
        }
    }
    int moving_axes = 0, pin_rotation = -1;
    bool is_pin = true;
    for (int k = 0; k < 6; ++k) {
        const TransformAxisRead& t = axes[k];
        const XMLElement* at = t.element ? t.element : r.element();
        if (!t.coordinates.empty()) {
            if (t.coordinates.size() != 1 || t.coordinates[0] != coordinate) {
                r.fail(at, "CustomJoint '" + joint + "': " + kAxes[k] + " is a function of '" +
                               t.coordinates[0] + "'" +
                               (t.coordinates.size() > 1 ? " and more" : "") +
                               "; musclesim reads CustomJoints of one coordinate, the joint's "
                               "own ('" +
                               coordinate + "')");
            }
            ++moving_axes;
            const bool is_identity = t.function == "LinearFunction" && t.coefficients.size() == 2 &&
                                     t.coefficients[0] == 1.0 && t.coefficients[1] == 0.0;
            is_pin = is_pin && k < 3 && is_identity && pin_rotation < 0;
            pin_rotation = k;
        } else if (t.function != "Constant" || t.coefficients.at(0) != 0.0) {
            is_pin = false;
        }
    }
    if (moving_axes == 0) {
        r.fail(r.element(), "CustomJoint '" + joint +
                                "' moves no coordinate: no TransformAxis "
                                "lists '" +
                                coordinate + "'");
    }
    if (is_pin) {
        joint_spec.axis = axes[pin_rotation].axis;
        return;
    }
    // Any other form of the one coordinate: Simbody's function-based mobilizer, as OpenSim
    // builds every CustomJoint. Its velocity map's derivative needs each function's second
    // derivative.
    for (int k = 0; k < 6; ++k) {
        const TransformAxisRead& t = axes[k];
        TransformAxisSpec spec;
        spec.axis = t.axis;
        spec.function = t.source ? t.source : std::make_shared<ConstantExcitation>(0.0);
        spec.of_coordinate = !t.coordinates.empty();
        if (spec.of_coordinate && std::isnan(spec.function->calcSecondDerivative(0.0))) {
            r.fail(t.element ? t.element : r.element(),
                   "CustomJoint '" + joint + "': " + kAxes[k] + " is a " + t.function +
                       ", which has no second derivative for the joint's motion (allowed: "
                       "Constant, LinearFunction, PolynomialFunction, Sine, SimmSpline, "
                       "GCVSpline, PiecewiseLinearFunction, MultiplierFunction of these)");
        }
        joint_spec.spatial_transform.push_back(spec);
    }
}

PinJointSpec readPinJoint(ElementReader r, const std::map<std::string, const XMLElement*>& bodies) {
    PinJointSpec joint;
    joint.name = r.name();
    // Its offset frames, by name.
    std::map<std::string, ResolvedFrame> frames;
    if (const XMLElement* list = r.child("frames")) {
        for (const XMLElement* f = list->FirstChildElement(); f; f = f->NextSiblingElement()) {
            if (detail::isIgnorableTag(f->Name())) {
                continue;
            }
            ElementReader frame(f, r.context());
            if (std::string(f->Name()) != "PhysicalOffsetFrame") {
                r.fail(f, "unsupported frame " + describe(f) + " in " + describe(r.element()) +
                              " (musclesim reads PhysicalOffsetFrame)");
            }
            const std::string parent = lastPathComponent(frame.text("socket_parent").value_or(""));
            if (parent != "ground" && !bodies.count(parent)) {
                frame.fail(f, describe(f) + ": socket_parent '" +
                                  frame.text("socket_parent").value_or("") +
                                  "' is not ground or a body of the model");
            }
            ResolvedFrame resolved{parent, {}};
            resolved.offset.translation_m = frame.vec3("translation", {0, 0, 0});
            resolved.offset.orientation_rad = frame.vec3("orientation", {0, 0, 0});
            frame.finish();
            frames[frame.name()] = resolved;
        }
    }
    auto resolve = [&](const char* socket) {
        const auto text = r.text(socket);
        if (!text) {
            r.fail(r.element(), describe(r.element()) + " has no <" + socket + ">");
        }
        const std::string name = lastPathComponent(*text);
        if (frames.count(name)) {
            return frames.at(name);
        }
        if (name == "ground" || bodies.count(name)) {
            return ResolvedFrame{name, {}};
        }
        r.fail(r.element()->FirstChildElement(socket),
               describe(r.element()) + ": <" + socket + "> '" + *text +
                   "' is not one of its frames, ground or a body");
    };
    const ResolvedFrame parent = resolve("socket_parent_frame");
    const ResolvedFrame child = resolve("socket_child_frame");
    joint.parent_body = parent.body;
    joint.parent_frame = parent.offset;
    joint.child_body = child.body;
    joint.child_frame = child.offset;

    const XMLElement* coordinates = r.child("coordinates");
    const XMLElement* coordinate =
        coordinates ? coordinates->FirstChildElement("Coordinate") : nullptr;
    if (!coordinate || coordinate->NextSiblingElement("Coordinate")) {
        r.fail(coordinates ? coordinates : r.element(),
               describe(r.element()) + " must have exactly one <Coordinate> (a pin has one)");
    }
    ElementReader c(coordinate, r.context());
    joint.coordinate_name = c.name();
    joint.default_value_rad = c.number("default_value", 0.0);
    joint.default_speed_radps = c.number("default_speed_value", 0.0);
    joint.locked = c.flag("locked", false);
    if (c.flag("prescribed", false)) {
        c.fail(coordinate->FirstChildElement("prescribed"),
               "a prescribed coordinate (" + describe(coordinate) + ") is not supported");
    }
    // Not part of forward dynamics in OpenSim: the range and clamped flag only limit values set
    // by the user, and the constraint flag only matters with constraints (which are refused).
    // The range only clamps a MovingPathPoint's argument in forward dynamics; clamped only
    // limits values set by the user.
    const auto range = c.numbers("range", 2, {joint.range_min_rad, joint.range_max_rad});
    joint.range_min_rad = range[0];
    joint.range_max_rad = range[1];
    c.ignore("clamped");
    c.ignore("is_free_to_satisfy_constraints");
    c.ignore("motion_type");
    c.ignore("prescribed_function");
    c.finish();
    if (std::string(r.element()->Name()) == "CustomJoint") {
        const XMLElement* transform = r.child("SpatialTransform");
        if (!transform) {
            r.fail(r.element(), describe(r.element()) + " has no <SpatialTransform>");
        }
        readSpatialTransform(ElementReader(transform, r.context()), joint);
    }
    r.finish();
    return joint;
}

/// Reads into `target` every row of `rows` that has a field and that `r` holds; each read one's
/// name, after `prefix`, goes to `explicit_set`. Returns the names of the rows `r` lacks.
template <class Target>
std::vector<std::string> readRows(ElementReader& r, const std::vector<PropertyRow<Target>>& rows,
                                  Target& target, const std::string& prefix,
                                  std::vector<std::string>& explicit_set) {
    std::vector<std::string> absent;
    for (const PropertyRow<Target>& row : rows) {
        if (!row.field) {
            continue;
        }
        const bool given = std::visit(
            [&](auto* field) {
                using Field = std::remove_pointer_t<decltype(field)>;
                if constexpr (std::is_same_v<Field, bool>) {
                    const auto value = r.flag(row.name);
                    if (value) {
                        *field = *value;
                    }
                    return value.has_value();
                } else {
                    const auto value = r.number(row.name);
                    if (value) {
                        *field = *value;
                    }
                    return value.has_value();
                }
            },
            row.field(target));
        if (given) {
            explicit_set.push_back(prefix + row.name);
        } else {
            absent.push_back(row.name);
        }
    }
    return absent;
}

void readCurve(ElementReader r, MillardMuscleParameters& p,
               std::vector<std::string>& explicit_set) {
    const std::string type = r.element()->Name();
    readRows(r, millardCurveProperties(type), p, type + ".", explicit_set);
    r.finish();
}

/// A MovingPathPoint's x_location, y_location and z_location (each a function, OpenSim's
/// default Constant 0) and their coordinate sockets, which must all name one coordinate (OpenSim
/// throws otherwise; an unnamed socket differs from a named one).
void readMovingLocation(ElementReader& point, PathPointSpec& spec) {
    const char* const kLocations[] = {"x_location", "y_location", "z_location"};
    const char* const kSockets[] = {"socket_x_coordinate", "socket_y_coordinate",
                                    "socket_z_coordinate"};
    std::string sockets[3];
    for (int k = 0; k < 3; ++k) {
        sockets[k] = lastPathComponent(point.text(kSockets[k]).value_or(""));
        spec.moving_location[k] = std::make_shared<ConstantExcitation>(0.0);
        if (const XMLElement* location = point.child(kLocations[k])) {
            const XMLElement* function = location->FirstChildElement();
            if (!function || function->NextSiblingElement()) {
                point.fail(location, "<" + std::string(kLocations[k]) + "> of " +
                                         describe(point.element()) +
                                         " must hold one function (e.g. a SimmSpline)");
            }
            ElementReader holder(location, point.context());
            holder.accept(function);
            spec.moving_location[k] = readOsimFunction(ElementReader(function, point.context()));
            holder.finish();
        }
    }
    if (sockets[0] != sockets[1] || sockets[1] != sockets[2]) {
        point.fail(point.element(), describe(point.element()) +
                                        ": its x, y and z coordinates are '" + sockets[0] + "', '" +
                                        sockets[1] + "' and '" + sockets[2] +
                                        "'; OpenSim requires one coordinate for all three");
    }
    if (sockets[0].empty()) { // OpenSim evaluates each function at 0: a fixed point
        for (int k = 0; k < 3; ++k) {
            spec.location_m[k] = spec.moving_location[k]->calcValue(0.0);
        }
        return;
    }
    spec.moving_coordinate = sockets[0];
}

std::vector<PathPointSpec> readPath(ElementReader r,
                                    const std::map<std::string, const XMLElement*>& bodies) {
    std::vector<PathPointSpec> points;
    const XMLElement* set = r.child("PathPointSet");
    if (!set) {
        r.fail(r.element(), describe(r.element()) + " has no <PathPointSet>");
    }
    ElementReader set_reader(set, r.context());
    for (const XMLElement* e : listObjects(set_reader)) {
        const std::string type = e->Name();
        if (type != "PathPoint" && type != "ConditionalPathPoint" && type != "MovingPathPoint") {
            r.fail(e, "unsupported path point " + describe(e) +
                          " (musclesim reads PathPoints, ConditionalPathPoints and "
                          "MovingPathPoints)");
        }
        ElementReader point(e, r.context());
        PathPointSpec spec;
        spec.name = point.name();
        const auto frame = point.text("socket_parent_frame");
        spec.body = lastPathComponent(frame.value_or(""));
        if (spec.body != "ground" && !bodies.count(spec.body)) {
            point.fail(e, describe(e) + ": socket_parent_frame '" + frame.value_or("") +
                              "' is not ground or a body of the model");
        }
        if (type == "MovingPathPoint") {
            readMovingLocation(point, spec);
        } else {
            spec.location_m = point.vec3("location", {0, 0, 0});
        }
        if (type == "ConditionalPathPoint") {
            const std::string coordinate = point.text("socket_coordinate").value_or("");
            if (coordinate.empty()) {
                point.fail(e, describe(e) + " names no socket_coordinate (OpenSim never puts such "
                                            "a point on the path: remove it)");
            }
            spec.condition_coordinate = lastPathComponent(coordinate);
            const auto range = point.numbers("range", 2, {0.0, 0.0});
            spec.range_min_rad = range[0];
            spec.range_max_rad = range[1];
        }
        point.finish();
        points.push_back(spec);
    }
    set_reader.finish();
    if (const XMLElement* wraps = r.child("PathWrapSet")) {
        ElementReader wrap_reader(wraps, r.context());
        if (!listObjects(wrap_reader).empty()) {
            r.fail(wraps, "path wrapping in " + describe(r.element()) + " is not supported");
        }
    }
    r.finish();
    return points;
}

/// A muscle must apply its force: a disabled one is refused.
void requireApplied(ElementReader& r) {
    if (!r.flag("appliesForce", true)) {
        r.fail(r.element()->FirstChildElement("appliesForce"),
               describe(r.element()) + " has appliesForce false; a disabled muscle is not "
                                       "supported (remove it from the model instead)");
    }
}

/// A muscle's <GeometryPath>, which it must have.
std::vector<PathPointSpec> readMusclePath(ElementReader& r,
                                          const std::map<std::string, const XMLElement*>& bodies) {
    const XMLElement* path = r.child("GeometryPath");
    if (!path) {
        r.fail(r.element(), describe(r.element()) + " has no <GeometryPath>");
    }
    return readPath(ElementReader(path, r.context()), bodies);
}

MuscleSpec readMuscle(ElementReader r, const std::map<std::string, const XMLElement*>& bodies) {
    MuscleSpec m;
    m.name = r.name();
    MillardMuscleParameters& p = m.parameters;
    auto& explicit_set = p.explicitly_set;
    requireApplied(r);
    readRows(r, millardMuscleProperties(), p, "", explicit_set);
    r.ignore("optimal_force"); // a PathActuator property the muscle does not use
    for (const std::string& curve : millardCurveTypes()) {
        if (const XMLElement* e = r.child(curve.c_str())) {
            readCurve(ElementReader(e, r.context()), p, explicit_set);
        }
    }
    m.path = readMusclePath(r, bodies);
    r.finish();
    return m;
}

/// OpenSim's Thelen2003Muscle: its properties, and the two flags OpenSim's class cannot honour.
MuscleSpec readThelenMuscle(ElementReader r,
                            const std::map<std::string, const XMLElement*>& bodies) {
    MuscleSpec m;
    m.name = r.name();
    m.type = MuscleType::Thelen2003Muscle;
    requireApplied(r);
    for (const char* flag : {"ignore_tendon_compliance", "ignore_activation_dynamics"}) {
        if (r.flag(flag, false)) {
            r.fail(r.element()->FirstChildElement(flag),
                   describe(r.element()) + " has " + flag +
                       " true; OpenSim's Thelen2003Muscle has only its elastic tendon and "
                       "activation dynamics (OpenSim refuses it too)");
        }
    }
    std::vector<std::string> given;
    readRows(r, detail::thelenMuscleProperties(), m.thelen, "", given);
    r.ignore("optimal_force"); // a PathActuator property the muscle does not use
    m.path = readMusclePath(r, bodies);
    r.finish();
    return m;
}

/// A set that may hold only what does not change the dynamics: reporters (which only record).
void requireNoDynamicsIn(ElementReader r, const std::vector<const XMLElement*>& members) {
    for (const XMLElement* e : members) {
        const std::string type = e->Name();
        const bool reporter = type.size() >= 8 && type.compare(type.size() - 8, 8, "Reporter") == 0;
        if (!reporter) {
            r.fail(e, "unsupported " + describe(e) + " in " + describe(r.element()) +
                          " (it would change the dynamics, and musclesim does not model it)");
        }
        r.accept(e);
    }
    r.finish();
}

void requireEmptySet(ElementReader r) {
    requireNoDynamicsIn(r, listObjects(r));
}

/// Where each named body and muscle was read, for readers that refer to them and for messages.
using ElementsByName = std::map<std::string, const XMLElement*>;

/// The members of `set` (a BodySet, JointSet, ...), each passed to `read` after checking that
/// its type is `type` (refused with `what` and a note on what musclesim reads otherwise).
template <class Read>
void readSetOf(const XMLElement* set, const OsimContext& context, const char* type,
               const std::string& what, const std::string& note, Read&& read) {
    ElementReader set_reader(set, context);
    for (const XMLElement* e : listObjects(set_reader)) {
        if (std::string(e->Name()) != type) {
            set_reader.fail(e, "unsupported " + what + " " + describe(e) + note);
        }
        read(e);
    }
    set_reader.finish();
}

void readBodySet(const XMLElement* set, const OsimContext& context, ModelSpec& model,
                 ElementsByName& bodies) {
    readSetOf(set, context, "Body", "body type", "", [&](const XMLElement* e) {
        model.bodies.push_back(readBody(ElementReader(e, context)));
        bodies[model.bodies.back().name] = e;
    });
}

void readJointSet(const XMLElement* set, const OsimContext& context, const ElementsByName& bodies,
                  ModelSpec& model) {
    ElementReader set_reader(set, context);
    for (const XMLElement* e : listObjects(set_reader)) {
        const std::string type = e->Name();
        if (type != "PinJoint" && type != "CustomJoint") {
            set_reader.fail(e, "unsupported joint " + describe(e) +
                                   " (musclesim reads PinJoint and CustomJoint)");
        }
        model.joints.push_back(readPinJoint(ElementReader(e, context), bodies));
    }
    set_reader.finish();
}

/// OpenSim's CoordinateLimitForce. OpenSim's defaults for its properties are not in musclesim's
/// reference data, so every one must be given (OpenSim writes them when they differ from its
/// defaults; a file that leaves one out is refused with its name).
CoordinateLimitSpec readCoordinateLimit(ElementReader r) {
    CoordinateLimitSpec limit;
    limit.name = r.name();
    const auto coordinate = r.text("coordinate");
    if (!coordinate || coordinate->empty()) {
        r.fail(r.element(), describe(r.element()) + " names no <coordinate>");
    }
    limit.coordinate = lastPathComponent(*coordinate);
    std::vector<std::string> given;
    const std::vector<std::string> absent =
        readRows(r, coordinateLimitProperties(), limit.parameters, "", given);
    if (!absent.empty()) {
        r.fail(r.element(), describe(r.element()) + " has no <" + absent.front() +
                                ">; musclesim needs every CoordinateLimitForce property given");
    }
    if (r.flag("compute_dissipation_energy", false)) {
        r.fail(r.element()->FirstChildElement("compute_dissipation_energy"),
               describe(r.element()) +
                   ": compute_dissipation_energy adds a state musclesim does not model");
    }
    try {
        CoordinateLimit check(limit.name, limit.parameters);
    } catch (const InvalidParameterError& e) {
        r.fail(r.element(), e.what());
    }
    r.finish();
    return limit;
}

void readForceSet(const XMLElement* set, const OsimContext& context, const ElementsByName& bodies,
                  ModelSpec& model, ElementsByName& muscles) {
    ElementReader set_reader(set, context);
    for (const XMLElement* e : listObjects(set_reader)) {
        const std::string type = e->Name();
        if (type == "Millard2012EquilibriumMuscle") {
            model.muscles.push_back(readMuscle(ElementReader(e, context), bodies));
            muscles[model.muscles.back().name] = e;
        } else if (type == "Thelen2003Muscle") {
            model.muscles.push_back(readThelenMuscle(ElementReader(e, context), bodies));
            muscles[model.muscles.back().name] = e;
        } else if (type == "CoordinateLimitForce") {
            model.coordinate_limits.push_back(readCoordinateLimit(ElementReader(e, context)));
        } else {
            set_reader.fail(e, "unsupported force " + describe(e) +
                                   " (musclesim reads Millard2012EquilibriumMuscle, "
                                   "Thelen2003Muscle and CoordinateLimitForce)");
        }
    }
    set_reader.finish();
}

/// Constraints would change the dynamics; musclesim models none.
void refuseConstraintSet(const XMLElement* set, const OsimContext& context) {
    ElementReader set_reader(set, context);
    for (const XMLElement* constraint : listObjects(set_reader)) {
        set_reader.fail(constraint, "unsupported " + describe(constraint) + " in " + describe(set) +
                                        " (it would change the dynamics, and musclesim does not "
                                        "model it)");
    }
    set_reader.finish();
}

/// OpenSim 4.x's `components` list: accepted when it holds reporters only.
void refuseDynamicComponents(const XMLElement* components, const OsimContext& context) {
    std::vector<const XMLElement*> members;
    for (const XMLElement* c = components->FirstChildElement(); c; c = c->NextSiblingElement()) {
        members.push_back(c);
    }
    requireNoDynamicsIn(ElementReader(components, context), members);
}

/// ModelSpec::validate, its message pointed at the muscle's or body's element when it names one.
void validateModel(const ModelSpec& model, const XMLElement* model_element,
                   const OsimContext& context, const ElementsByName& bodies,
                   const ElementsByName& muscles) {
    try {
        model.validate();
    } catch (const InvalidModelError& e) {
        const ElementsByName* named = e.getElementKind() == ModelElementKind::Muscle ? &muscles
                                      : e.getElementKind() == ModelElementKind::Body ? &bodies
                                                                                     : nullptr;
        const XMLElement* at = model_element;
        if (named) {
            const auto found = named->find(e.getElementName());
            at = found != named->end() ? found->second : at;
        }
        context.fail(at, e.what());
    }
}

} // namespace

ModelSpec detail::readModelElement(const XMLElement* model_element, const OsimContext& context,
                                   const std::vector<ControllerSetSource>& added_controllers) {
    ElementReader r(model_element, context);
    ModelSpec model;
    model.name = r.name().empty() ? "model" : r.name();
    model.gravity_mps2 = r.vec3("gravity", model.gravity_mps2);
    r.ignore("Ground");
    r.ignore("defaults");
    r.ignore("assembly_accuracy");

    ElementsByName bodies, muscles;
    if (const XMLElement* set = r.child("BodySet")) {
        readBodySet(set, context, model, bodies);
    }
    if (const XMLElement* set = r.child("JointSet")) {
        readJointSet(set, context, bodies, model);
    }
    if (const XMLElement* set = r.child("ForceSet")) {
        readForceSet(set, context, bodies, model, muscles);
    }
    std::vector<detail::ControllerSetSource> controllers = {{r.child("ControllerSet"), &context}};
    controllers.insert(controllers.end(), added_controllers.begin(), added_controllers.end());
    detail::readControllerSet(controllers, muscles, model);
    if (const XMLElement* set = r.child("ConstraintSet")) {
        refuseConstraintSet(set, context);
    }
    if (const XMLElement* set = r.child("ComponentSet")) {
        requireEmptySet(ElementReader(set, context));
    }
    if (const XMLElement* components = r.child("components")) {
        refuseDynamicComponents(components, context);
    }
    r.finish();
    validateModel(model, model_element, context, bodies, muscles);
    return model;
}

std::shared_ptr<const ExcitationSource> parseOsimFunctionText(const std::string& xml,
                                                              const std::string& source_name) {
    tinyxml2::XMLDocument document;
    XMLElement* root = detail::parseOpenSimDocument(document, xml, source_name);
    const XMLElement* function = root->FirstChildElement();
    if (!function) {
        throw OsimError(source_name + ":" + std::to_string(root->GetLineNum()) +
                        ": <OpenSimDocument> holds no function");
    }
    OsimContext context{source_name, {}};
    return detail::readOsimFunction(ElementReader(function, context));
}

std::shared_ptr<const ExcitationSource> readOsimFunctionFile(const std::string& path) {
    return parseOsimFunctionText(detail::readWholeFile(path, "function file"), path);
}

ModelSpec
detail::parseOsimTextWithControllers(const std::string& xml, const std::string& source_name,
                                     const std::vector<PropertySetting>& settings,
                                     const std::vector<ControllerSetSource>& added_controllers) {
    tinyxml2::XMLDocument document;
    XMLElement* root = detail::parseOpenSimDocument(document, xml, source_name);
    OsimContext context{source_name, {}};
    XMLElement* model = detail::modelElementOf(root, source_name);
    for (const PropertySetting& setting : settings) {
        detail::applySetting(document, model, setting, context);
    }
    return detail::readModelElement(model, context, added_controllers);
}

ModelSpec parseOsimText(const std::string& xml, const std::string& source_name,
                        const std::vector<PropertySetting>& settings) {
    return detail::parseOsimTextWithControllers(xml, source_name, settings, {});
}

std::string readOsimFileText(const std::string& path) {
    return detail::readWholeFile(path, "model file");
}

ModelSpec readOsimFile(const std::string& path, const std::vector<PropertySetting>& settings) {
    return parseOsimText(readOsimFileText(path), path, settings);
}

} // namespace musclesim::io
