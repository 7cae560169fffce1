// OpenSim 4.5.2's order of the properties musclesim reads, per object type: the order of the
// classes' property declarations, base class first, as OpenSim's Object::print writes them (the
// files in data/osim/ and data/simulations_t2/ show it). Only the relative order matters.

#include "OsimPropertyOrder.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <vector>

namespace musclesim::io::detail {

using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

namespace {

const std::vector<std::string>* openSimOrderOf(const std::string& type) {
    static const std::map<std::string, std::vector<std::string>> kOrder = {
        {"Model",
         {"assembly_accuracy", "gravity", "Ground", "BodySet", "JointSet", "ControllerSet",
          "ConstraintSet", "ForceSet", "MarkerSet", "ContactGeometrySet", "ProbeSet",
          "ComponentSet"}},
        {"Body", {"FrameGeometry", "attached_geometry", "mass", "mass_center", "inertia"}},
        {"PhysicalOffsetFrame", {"FrameGeometry", "socket_parent", "translation", "orientation"}},
        {"PinJoint", {"socket_parent_frame", "socket_child_frame", "coordinates", "frames"}},
        {"Coordinate",
         {"default_value", "default_speed_value", "range", "clamped", "locked",
          "prescribed_function", "prescribed", "is_free_to_satisfy_constraints"}},
        {"Millard2012EquilibriumMuscle",
         {"appliesForce",
          "min_control",
          "max_control",
          "GeometryPath",
          "optimal_force",
          "max_isometric_force",
          "optimal_fiber_length",
          "tendon_slack_length",
          "pennation_angle_at_optimal",
          "max_contraction_velocity",
          "ignore_tendon_compliance",
          "ignore_activation_dynamics",
          "fiber_damping",
          "default_activation",
          "default_fiber_length",
          "activation_time_constant",
          "deactivation_time_constant",
          "minimum_activation",
          "maximum_pennation_angle",
          "ActiveForceLengthCurve",
          "ForceVelocityCurve",
          "FiberForceLengthCurve",
          "TendonForceLengthCurve"}},
        {"ActiveForceLengthCurve",
         {"min_norm_active_fiber_length", "transition_norm_fiber_length",
          "max_norm_active_fiber_length", "shallow_ascending_slope", "minimum_value"}},
        {"ForceVelocityCurve",
         {"concentric_slope_at_vmax", "concentric_slope_near_vmax", "isometric_slope",
          "eccentric_slope_at_vmax", "eccentric_slope_near_vmax",
          "max_eccentric_velocity_force_multiplier", "concentric_curviness",
          "eccentric_curviness"}},
        {"FiberForceLengthCurve",
         {"strain_at_zero_force", "strain_at_one_norm_force", "stiffness_at_low_force",
          "stiffness_at_one_norm_force", "curviness"}},
        {"TendonForceLengthCurve",
         {"strain_at_one_norm_force", "stiffness_at_one_norm_force", "norm_force_at_toe_end",
          "curviness"}},
        {"PathPoint", {"socket_parent_frame", "location"}},
        {"CoordinateLimitForce",
         {"appliesForce", "coordinate", "upper_stiffness", "upper_limit", "lower_stiffness",
          "lower_limit", "damping", "transition", "compute_dissipation_energy"}},
        {"PrescribedController",
         {"appliesForce", "socket_actuators", "FunctionSet", "controls_file",
          "interpolation_method"}},
    };
    const auto it = kOrder.find(type);
    return it == kOrder.end() ? nullptr : &it->second;
}

constexpr const char* kAllDefaultsComment =
    "All properties of this object have their default values.";

} // namespace

void insertProperty(XMLElement* object, XMLElement* property) {
    for (XMLNode* c = object->FirstChild(); c; c = c->NextSibling()) {
        if (c->ToComment() && std::strcmp(c->Value(), kAllDefaultsComment) == 0) {
            object->DeleteChild(c);
            break;
        }
    }
    const std::vector<std::string>* order = openSimOrderOf(object->Name());
    const auto rank = [&](const char* tag) {
        const auto it = std::find(order->begin(), order->end(), tag);
        return it == order->end() ? -1 : static_cast<int>(it - order->begin());
    };
    const int own_rank = order ? rank(property->Name()) : -1;
    if (own_rank >= 0) {
        for (XMLElement* c = object->FirstChildElement(); c; c = c->NextSiblingElement()) {
            if (rank(c->Name()) > own_rank) {
                // Before `c` and the comment OpenSim writes above it.
                XMLNode* before = c->PreviousSibling();
                while (before && before->ToComment()) {
                    before = before->PreviousSibling();
                }
                if (before) {
                    object->InsertAfterChild(before, property);
                } else {
                    object->InsertFirstChild(property);
                }
                return;
            }
        }
    }
    object->InsertEndChild(property);
}

} // namespace musclesim::io::detail
