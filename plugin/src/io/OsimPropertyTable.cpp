// OpenSim 4.5.2's properties of the element types musclesim reads numbers from, in the order of
// the classes' property declarations, base class first, as Object::print writes them (the files
// in data/osim/ and data/simulations_t2/ show it).

#include "OsimPropertyTable.h"

#include <map>

namespace musclesim::io::detail {

namespace {

using Muscle = MillardMuscleParameters;

/// The field `Member` of the target.
template <auto Member, class Target> PropertyField member(Target& target) {
    return &(target.*Member);
}
/// The field `Inner` of the target's member `Outer` (a curve's or the activation's parameters).
template <auto Outer, auto Inner, class Target> PropertyField nested(Target& target) {
    return &((target.*Outer).*Inner);
}

template <auto Inner> PropertyField activeForceLength(Muscle& p) {
    return nested<&Muscle::active_force_length, Inner>(p);
}
template <auto Inner> PropertyField forceVelocity(Muscle& p) {
    return nested<&Muscle::force_velocity, Inner>(p);
}
template <auto Inner> PropertyField fiberForceLength(Muscle& p) {
    return nested<&Muscle::fiber_force_length, Inner>(p);
}
template <auto Inner> PropertyField tendonForceLength(Muscle& p) {
    return nested<&Muscle::tendon_force_length, Inner>(p);
}
template <auto Inner> PropertyField activation(Muscle& p) {
    return nested<&Muscle::activation, Inner>(p);
}

using AFL = ActiveForceLengthParameters;
using FV = ForceVelocityParameters;
using FFL = FiberForceLengthParameters;
using TFL = TendonForceLengthParameters;
using Activation = ActivationParameters;
using Limit = CoordinateLimitParameters;

const std::map<std::string, std::vector<MuscleRow>>& curveTables() {
    static const std::map<std::string, std::vector<MuscleRow>> kCurves = {
        {"ActiveForceLengthCurve",
         {{"min_norm_active_fiber_length", &activeForceLength<&AFL::min_norm_active_fiber_length>,
           "l_opt"},
          {"transition_norm_fiber_length", &activeForceLength<&AFL::transition_norm_fiber_length>,
           "l_opt"},
          {"max_norm_active_fiber_length", &activeForceLength<&AFL::max_norm_active_fiber_length>,
           "l_opt"},
          {"shallow_ascending_slope", &activeForceLength<&AFL::shallow_ascending_slope>,
           "F_max/l_opt"},
          {"minimum_value", &activeForceLength<&AFL::minimum_value>, "F_max"}}},
        {"ForceVelocityCurve",
         {{"concentric_slope_at_vmax", &forceVelocity<&FV::concentric_slope_at_vmax>,
           "F_max/v_max"},
          {"concentric_slope_near_vmax", &forceVelocity<&FV::concentric_slope_near_vmax>,
           "F_max/v_max"},
          {"isometric_slope", &forceVelocity<&FV::isometric_slope>, "F_max/v_max"},
          {"eccentric_slope_at_vmax", &forceVelocity<&FV::eccentric_slope_at_vmax>, "F_max/v_max"},
          {"eccentric_slope_near_vmax", &forceVelocity<&FV::eccentric_slope_near_vmax>,
           "F_max/v_max"},
          {"max_eccentric_velocity_force_multiplier",
           &forceVelocity<&FV::max_eccentric_velocity_force_multiplier>, "F_max"},
          {"concentric_curviness", &forceVelocity<&FV::concentric_curviness>, "1"},
          {"eccentric_curviness", &forceVelocity<&FV::eccentric_curviness>, "1"}}},
        {"FiberForceLengthCurve",
         {{"strain_at_zero_force", &fiberForceLength<&FFL::strain_at_zero_force>, "l_opt"},
          {"strain_at_one_norm_force", &fiberForceLength<&FFL::strain_at_one_norm_force>, "l_opt"},
          {"stiffness_at_low_force", &fiberForceLength<&FFL::stiffness_at_low_force>,
           "F_max/l_opt"},
          {"stiffness_at_one_norm_force", &fiberForceLength<&FFL::stiffness_at_one_norm_force>,
           "F_max/l_opt"},
          {"curviness", &fiberForceLength<&FFL::curviness>, "1"}}},
        {"TendonForceLengthCurve",
         {{"strain_at_one_norm_force", &tendonForceLength<&TFL::strain_at_one_norm_force>, "l_s"},
          {"stiffness_at_one_norm_force", &tendonForceLength<&TFL::stiffness_at_one_norm_force>,
           "F_max/l_s"},
          {"norm_force_at_toe_end", &tendonForceLength<&TFL::norm_force_at_toe_end>, "F_max"},
          {"curviness", &tendonForceLength<&TFL::curviness>, "1"}}},
    };
    return kCurves;
}

/// The names of `rows`, in their order.
template <class Row> std::vector<std::string> namesOf(const std::vector<Row>& rows) {
    std::vector<std::string> names;
    for (const Row& row : rows) {
        names.push_back(row.name);
    }
    return names;
}

} // namespace

const std::vector<MuscleRow>& millardMuscleProperties() {
    static const std::vector<MuscleRow> kRows = {
        {"appliesForce", nullptr}, // must be true: a disabled muscle is refused
        {"min_control", &member<&Muscle::min_control>, "1"},
        {"max_control", &member<&Muscle::max_control>, "1"},
        {"GeometryPath", nullptr},
        {"optimal_force", nullptr}, // a PathActuator property the muscle does not use
        {"max_isometric_force", &member<&Muscle::max_isometric_force>, "N"},
        {"optimal_fiber_length", &member<&Muscle::optimal_fiber_length>, "m"},
        {"tendon_slack_length", &member<&Muscle::tendon_slack_length>, "m"},
        {"pennation_angle_at_optimal", &member<&Muscle::pennation_angle_at_optimal>, "rad"},
        {"max_contraction_velocity", &member<&Muscle::max_contraction_velocity>, "l_opt/s"},
        {"ignore_tendon_compliance", &member<&Muscle::ignore_tendon_compliance>},
        {"ignore_activation_dynamics", &member<&Muscle::ignore_activation_dynamics>},
        {"fiber_damping", &member<&Muscle::fiber_damping>, "F_max/v_max"},
        {"default_activation", &member<&Muscle::default_activation>, "1"},
        {"default_fiber_length", &member<&Muscle::default_fiber_length>, "m"},
        {"activation_time_constant", &activation<&Activation::activation_time_constant_s>, "s"},
        {"deactivation_time_constant", &activation<&Activation::deactivation_time_constant_s>, "s"},
        {"minimum_activation", &activation<&Activation::minimum_activation>, "1"},
        {"maximum_pennation_angle", &member<&Muscle::maximum_pennation_angle>, "rad"},
        {"ActiveForceLengthCurve", nullptr},
        {"ForceVelocityCurve", nullptr},
        {"FiberForceLengthCurve", nullptr},
        {"TendonForceLengthCurve", nullptr},
    };
    return kRows;
}

const std::vector<ThelenRow>& thelenMuscleProperties() {
    using Thelen = ThelenMuscleParameters;
    using ThelenFV = ThelenForceVelocityParameters;
    static const std::vector<ThelenRow> kRows = {
        {"appliesForce", nullptr}, // must be true: a disabled muscle is refused
        {"min_control", &member<&Thelen::min_control>, "1"},
        {"max_control", &member<&Thelen::max_control>, "1"},
        {"GeometryPath", nullptr},
        {"optimal_force", nullptr}, // a PathActuator property the muscle does not use
        {"max_isometric_force", &member<&Thelen::max_isometric_force>, "N"},
        {"optimal_fiber_length", &member<&Thelen::optimal_fiber_length>, "m"},
        {"tendon_slack_length", &member<&Thelen::tendon_slack_length>, "m"},
        {"pennation_angle_at_optimal", &member<&Thelen::pennation_angle_at_optimal>, "rad"},
        {"max_contraction_velocity", &member<&Thelen::max_contraction_velocity>, "l_opt/s"},
        {"ignore_tendon_compliance", nullptr},   // must be false: OpenSim has no other form
        {"ignore_activation_dynamics", nullptr}, // must be false, likewise
        {"default_activation", &member<&Thelen::default_activation>, "1"},
        {"default_fiber_length", &member<&Thelen::default_fiber_length>, "m"},
        {"FmaxTendonStrain", &member<&Thelen::FmaxTendonStrain>, "l_s"},
        {"FmaxMuscleStrain", &member<&Thelen::FmaxMuscleStrain>, "l_opt"},
        {"KshapeActive", &member<&Thelen::KshapeActive>, "1"},
        {"KshapePassive", &member<&Thelen::KshapePassive>, "1"},
        {"Af", &nested<&Thelen::force_velocity, &ThelenFV::Af, Thelen>, "1"},
        {"Flen", &nested<&Thelen::force_velocity, &ThelenFV::Flen, Thelen>, "F_max"},
        {"fv_linear_extrap_threshold",
         &nested<&Thelen::force_velocity, &ThelenFV::fv_linear_extrap_threshold, Thelen>, "1"},
        {"maximum_pennation_angle", &member<&Thelen::maximum_pennation_angle>, "rad"},
        {"activation_time_constant",
         &nested<&Thelen::activation, &Activation::activation_time_constant_s, Thelen>, "s"},
        {"deactivation_time_constant",
         &nested<&Thelen::activation, &Activation::deactivation_time_constant_s, Thelen>, "s"},
        {"minimum_activation",
         &nested<&Thelen::activation, &Activation::minimum_activation, Thelen>, "1"},
    };
    return kRows;
}

const std::vector<std::string>& millardCurveTypes() {
    static const std::vector<std::string> kTypes = {"ActiveForceLengthCurve", "ForceVelocityCurve",
                                                    "FiberForceLengthCurve",
                                                    "TendonForceLengthCurve"};
    return kTypes;
}

const std::vector<MuscleRow>& millardCurveProperties(const std::string& curve_type) {
    return curveTables().at(curve_type);
}

const std::vector<LimitRow>& coordinateLimitProperties() {
    static const std::vector<LimitRow> kRows = {
        {"upper_stiffness", &member<&Limit::upper_stiffness>, "N m/deg"},
        {"upper_limit", &member<&Limit::upper_limit>, "deg"},
        {"lower_stiffness", &member<&Limit::lower_stiffness>, "N m/deg"},
        {"lower_limit", &member<&Limit::lower_limit>, "deg"},
        {"damping", &member<&Limit::damping>, "N m s/deg"},
        {"transition", &member<&Limit::transition>, "deg"},
    };
    return kRows;
}

const std::vector<std::string>* propertyOrderOf(const std::string& type) {
    static const std::map<std::string, std::vector<std::string>> kOrder = [] {
        std::map<std::string, std::vector<std::string>> order = {
            {"Model",
             {"assembly_accuracy", "gravity", "Ground", "BodySet", "JointSet", "ControllerSet",
              "ConstraintSet", "ForceSet", "MarkerSet", "ContactGeometrySet", "ProbeSet",
              "ComponentSet"}},
            {"Body", {"FrameGeometry", "attached_geometry", "mass", "mass_center", "inertia"}},
            {"PhysicalOffsetFrame",
             {"FrameGeometry", "socket_parent", "translation", "orientation"}},
            {"PinJoint", {"socket_parent_frame", "socket_child_frame", "coordinates", "frames"}},
            {"Coordinate",
             {"default_value", "default_speed_value", "range", "clamped", "locked",
              "prescribed_function", "prescribed", "is_free_to_satisfy_constraints"}},
            {"PathPoint", {"socket_parent_frame", "location"}},
            {"PrescribedController",
             {"appliesForce", "socket_actuators", "FunctionSet", "controls_file",
              "interpolation_method"}},
        };
        order["Millard2012EquilibriumMuscle"] = namesOf(millardMuscleProperties());
        order["Thelen2003Muscle"] = namesOf(thelenMuscleProperties());
        for (const std::string& curve : millardCurveTypes()) {
            order[curve] = namesOf(millardCurveProperties(curve));
        }
        std::vector<std::string> limit = {"appliesForce", "coordinate"};
        for (const std::string& name : namesOf(coordinateLimitProperties())) {
            limit.push_back(name);
        }
        limit.push_back("compute_dissipation_energy");
        order["CoordinateLimitForce"] = limit;
        return order;
    }();
    const auto it = kOrder.find(type);
    return it == kOrder.end() ? nullptr : &it->second;
}

} // namespace musclesim::io::detail
