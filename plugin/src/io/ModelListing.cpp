#include "musclesim/io/ModelListing.h"

#include "musclesim/base/NumberText.h"

#include <optional>

namespace musclesim::io {

namespace {

/// Appends `component.property = value` lines.
class Lines {
public:
    explicit Lines(std::string& out) : m_out(out) {}

    void add(const std::string& name, const std::string& value) {
        m_out += name + " = " + value + "\n";
    }
    void add(const std::string& name, double value) { add(name, formatNumber(value)); }
    void add(const std::string& name, bool value) {
        add(name, std::string(value ? "true" : "false"));
    }
    void add(const std::string& name, const std::optional<double>& value) {
        add(name, value ? formatNumber(*value)
                        : std::string("(not given: from the curve's other "
                                      "properties)"));
    }
    template <std::size_t N>
    void add(const std::string& name, const std::array<double, N>& values) {
        std::string text;
        for (double v : values) {
            text += (text.empty() ? "" : " ") + formatNumber(v);
        }
        add(name, text);
    }

private:
    std::string& m_out;
};

void listFrame(Lines& lines, const std::string& joint, const char* which, const std::string& body,
               const OffsetFrameSpec& frame) {
    lines.add(joint + "." + which + "_body", body);
    lines.add(joint + "." + which + "_frame.translation", frame.translation_m);
    lines.add(joint + "." + which + "_frame.orientation", frame.orientation_rad);
}

void listJoint(Lines& lines, const PinJointSpec& j) {
    listFrame(lines, j.name, "parent", j.parent_body, j.parent_frame);
    listFrame(lines, j.name, "child", j.child_body, j.child_frame);
    const std::string c = j.coordinate_name;
    lines.add(c + ".default_value", j.default_value_rad);
    lines.add(c + ".default_speed_value", j.default_speed_radps);
    lines.add(c + ".locked", j.locked);
}

void listCurves(Lines& lines, const std::string& m, const MillardMuscleParameters& p) {
    const std::string afl = m + ".ActiveForceLengthCurve.";
    const auto& a = p.active_force_length;
    lines.add(afl + "min_norm_active_fiber_length", a.min_norm_active_fiber_length);
    lines.add(afl + "transition_norm_fiber_length", a.transition_norm_fiber_length);
    lines.add(afl + "max_norm_active_fiber_length", a.max_norm_active_fiber_length);
    lines.add(afl + "shallow_ascending_slope", a.shallow_ascending_slope);
    lines.add(afl + "minimum_value", a.minimum_value);
    const std::string fv = m + ".ForceVelocityCurve.";
    const auto& v = p.force_velocity;
    lines.add(fv + "concentric_slope_at_vmax", v.concentric_slope_at_vmax);
    lines.add(fv + "concentric_slope_near_vmax", v.concentric_slope_near_vmax);
    lines.add(fv + "isometric_slope", v.isometric_slope);
    lines.add(fv + "eccentric_slope_at_vmax", v.eccentric_slope_at_vmax);
    lines.add(fv + "eccentric_slope_near_vmax", v.eccentric_slope_near_vmax);
    lines.add(fv + "max_eccentric_velocity_force_multiplier",
              v.max_eccentric_velocity_force_multiplier);
    lines.add(fv + "concentric_curviness", v.concentric_curviness);
    lines.add(fv + "eccentric_curviness", v.eccentric_curviness);
    const std::string ffl = m + ".FiberForceLengthCurve.";
    const auto& f = p.fiber_force_length;
    lines.add(ffl + "strain_at_zero_force", f.strain_at_zero_force);
    lines.add(ffl + "strain_at_one_norm_force", f.strain_at_one_norm_force);
    lines.add(ffl + "stiffness_at_low_force", f.stiffness_at_low_force);
    lines.add(ffl + "stiffness_at_one_norm_force", f.stiffness_at_one_norm_force);
    lines.add(ffl + "curviness", f.curviness);
    const std::string tfl = m + ".TendonForceLengthCurve.";
    const auto& t = p.tendon_force_length;
    lines.add(tfl + "strain_at_one_norm_force", t.strain_at_one_norm_force);
    lines.add(tfl + "stiffness_at_one_norm_force", t.stiffness_at_one_norm_force);
    lines.add(tfl + "norm_force_at_toe_end", t.norm_force_at_toe_end);
    lines.add(tfl + "curviness", t.curviness);
}

void listMuscle(Lines& lines, const MuscleSpec& muscle) {
    const std::string m = muscle.name;
    const MillardMuscleParameters& p = muscle.parameters;
    lines.add(m + ".min_control", p.min_control);
    lines.add(m + ".max_control", p.max_control);
    lines.add(m + ".max_isometric_force", p.max_isometric_force);
    lines.add(m + ".optimal_fiber_length", p.optimal_fiber_length);
    lines.add(m + ".tendon_slack_length", p.tendon_slack_length);
    lines.add(m + ".pennation_angle_at_optimal", p.pennation_angle_at_optimal);
    lines.add(m + ".max_contraction_velocity", p.max_contraction_velocity);
    lines.add(m + ".ignore_tendon_compliance", p.ignore_tendon_compliance);
    lines.add(m + ".ignore_activation_dynamics", p.ignore_activation_dynamics);
    lines.add(m + ".fiber_damping", p.fiber_damping);
    lines.add(m + ".default_activation", p.default_activation);
    lines.add(m + ".default_fiber_length", p.default_fiber_length);
    lines.add(m + ".activation_time_constant", p.activation.activation_time_constant_s);
    lines.add(m + ".deactivation_time_constant", p.activation.deactivation_time_constant_s);
    lines.add(m + ".minimum_activation", p.activation.minimum_activation);
    lines.add(m + ".maximum_pennation_angle", p.maximum_pennation_angle);
    lines.add(m + ".activation_formulation", std::string(toString(p.activation.formulation)));
    listCurves(lines, m, p);
    std::string given;
    for (const std::string& property : p.explicitly_set) {
        given += (given.empty() ? "" : " ") + property;
    }
    lines.add(m + ".given_in_file", given.empty() ? std::string("(none)") : given);
    for (const PathPointSpec& point : muscle.path) {
        std::string location;
        for (double x : point.location_m) {
            location += " " + formatNumber(x);
        }
        lines.add(m + ".path." + point.name, point.body + location);
    }
    lines.add(m + ".excitation",
              muscle.excitation ? muscle.excitation->describe() : std::string("constant 0"));
    for (const ReflexSpec& reflex : muscle.reflexes) {
        lines.add(m + ".reflex." + reflex.name, reflex.law->describe() + "; delay " +
                                                    formatNumber(reflex.delay_s) + " s, lag " +
                                                    formatNumber(reflex.lag_s) + " s");
    }
}

void listLimit(Lines& lines, const CoordinateLimitSpec& limit) {
    const std::string l = limit.name;
    const CoordinateLimitParameters& p = limit.parameters;
    lines.add(l + ".coordinate", limit.coordinate);
    lines.add(l + ".upper_stiffness", p.upper_stiffness);
    lines.add(l + ".upper_limit", p.upper_limit);
    lines.add(l + ".lower_stiffness", p.lower_stiffness);
    lines.add(l + ".lower_limit", p.lower_limit);
    lines.add(l + ".damping", p.damping);
    lines.add(l + ".transition", p.transition);
}

} // namespace

std::string listModelProperties(const ModelSpec& model) {
    std::string out;
    Lines lines(out);
    lines.add("model.name", model.name);
    lines.add("model.gravity", model.gravity_mps2);
    for (const BodySpec& body : model.bodies) {
        lines.add(body.name + ".mass", body.mass_kg);
        lines.add(body.name + ".mass_center", body.mass_center_m);
        lines.add(body.name + ".inertia", body.inertia_kgm2);
    }
    for (const PinJointSpec& joint : model.joints) {
        listJoint(lines, joint);
    }
    for (const MuscleSpec& muscle : model.muscles) {
        listMuscle(lines, muscle);
    }
    for (const CoordinateLimitSpec& limit : model.coordinate_limits) {
        listLimit(lines, limit);
    }
    return out;
}

} // namespace musclesim::io
