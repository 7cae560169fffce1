#include "musclesim/io/ModelListing.h"

#include "OsimPropertyTable.h"

#include "musclesim/base/NumberText.h"

#include <array>
#include <optional>
#include <type_traits>

namespace musclesim::io {

namespace {

/// Collects `component.property` entries, each number with its unit.
class Lines {
public:
    explicit Lines(std::vector<ListedProperty>& out) : m_out(out) {}

    void add(const std::string& name, double value, const char* unit) { push(name, value, unit); }
    void add(const std::string& name, bool value) { push(name, value, ""); }
    void add(const std::string& name, const std::string& value) { push(name, value, ""); }
    void add(const std::string& name, const char* value) = delete; // would become a bool
    void add(const std::string& name, const std::optional<double>& value, const char* unit) {
        push(name, value ? ListedValue(*value) : ListedValue(std::monostate{}), unit);
    }
    template <std::size_t N>
    void add(const std::string& name, const std::array<double, N>& values, const char* unit) {
        push(name, std::vector<double>(values.begin(), values.end()), unit);
    }
    /// Every row of `rows` that has a field, as `prefix` + its name. `target` is a copy: a row's
    /// field points into a mutable Target.
    template <class Target>
    void addRows(const std::string& prefix, const std::vector<detail::PropertyRow<Target>>& rows,
                 Target target) {
        for (const detail::PropertyRow<Target>& row : rows) {
            if (!row.field) {
                continue;
            }
            std::visit(
                [&](auto* field) {
                    if constexpr (std::is_same_v<decltype(field), bool*>) {
                        add(prefix + row.name, *field);
                    } else {
                        add(prefix + row.name, *field, row.unit);
                    }
                },
                row.field(target));
        }
    }

private:
    void push(const std::string& name, ListedValue value, const char* unit) {
        m_out.push_back({name, std::move(value), unit ? unit : ""});
    }

    std::vector<ListedProperty>& m_out;
};

void listFrame(Lines& lines, const std::string& joint, const char* which, const std::string& body,
               const OffsetFrameSpec& frame) {
    lines.add(joint + "." + which + "_body", body);
    lines.add(joint + "." + which + "_frame.translation", frame.translation_m, "m");
    lines.add(joint + "." + which + "_frame.orientation", frame.orientation_rad, "rad");
}

void listJoint(Lines& lines, const PinJointSpec& j) {
    listFrame(lines, j.name, "parent", j.parent_body, j.parent_frame);
    listFrame(lines, j.name, "child", j.child_body, j.child_frame);
    const std::string c = j.coordinate_name;
    lines.add(c + ".default_value", j.default_value_rad, "rad");
    lines.add(c + ".default_speed_value", j.default_speed_radps, "rad/s");
    lines.add(c + ".locked", j.locked);
    lines.add(c + ".range", std::array<double, 2>{j.range_min_rad, j.range_max_rad}, "rad");
}

void listMuscle(Lines& lines, const MuscleSpec& muscle) {
    const std::string m = muscle.name;
    lines.add(m + ".type", std::string(toString(muscle.type)));
    if (muscle.type == MuscleType::Thelen2003Muscle) {
        lines.addRows(m + ".", detail::thelenMuscleProperties(), muscle.thelen);
        lines.add(m + ".activation_formulation",
                  std::string(toString(muscle.thelen.activation.formulation)));
    } else {
        const MillardMuscleParameters& p = muscle.parameters;
        lines.addRows(m + ".", detail::millardMuscleProperties(), p);
        lines.add(m + ".activation_formulation", std::string(toString(p.activation.formulation)));
        for (const std::string& curve : detail::millardCurveTypes()) {
            lines.addRows(m + "." + curve + ".", detail::millardCurveProperties(curve), p);
        }
        std::string given;
        for (const std::string& property : p.explicitly_set) {
            given += (given.empty() ? "" : " ") + property;
        }
        lines.add(m + ".given_in_file", given.empty() ? std::string("(none)") : given);
    }
    for (const PathPointSpec& point : muscle.path) {
        std::string location;
        for (double x : point.location_m) {
            location += " " + formatNumber(x);
        }
        if (point.isMoving()) { // a MovingPathPoint
            location = " moving with " + point.moving_coordinate + ": x " +
                       point.moving_location[0]->describe() + "; y " +
                       point.moving_location[1]->describe() + "; z " +
                       point.moving_location[2]->describe();
        }
        if (!point.condition_coordinate.empty()) { // a ConditionalPathPoint
            location += " (on the path while " + point.condition_coordinate + " is in [" +
                        formatNumber(point.range_min_rad) + ", " +
                        formatNumber(point.range_max_rad) + "] rad)";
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
    lines.add(l + ".coordinate", limit.coordinate);
    lines.addRows(l + ".", detail::coordinateLimitProperties(), limit.parameters);
}

} // namespace

std::vector<ListedProperty> listModelPropertyValues(const ModelSpec& model) {
    std::vector<ListedProperty> out;
    Lines lines(out);
    lines.add("model.name", model.name);
    lines.add("model.gravity", model.gravity_mps2, "m/s^2");
    for (const BodySpec& body : model.bodies) {
        lines.add(body.name + ".mass", body.mass_kg, "kg");
        lines.add(body.name + ".mass_center", body.mass_center_m, "m");
        lines.add(body.name + ".inertia", body.inertia_kgm2, "kg m^2");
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

std::string formatListedValue(const ListedValue& value) {
    struct Format {
        std::string operator()(double v) const { return formatNumber(v); }
        std::string operator()(bool v) const { return v ? "true" : "false"; }
        std::string operator()(const std::string& v) const { return v; }
        std::string operator()(const std::vector<double>& values) const {
            std::string text;
            for (double v : values) {
                text += (text.empty() ? "" : " ") + formatNumber(v);
            }
            return text;
        }
        std::string operator()(std::monostate) const {
            return "(not given: from the curve's other properties)";
        }
    };
    return std::visit(Format{}, value);
}

std::string listModelProperties(const ModelSpec& model) {
    std::string out;
    for (const ListedProperty& property : listModelPropertyValues(model)) {
        out += property.name + " = " + formatListedValue(property.value) +
               (property.unit.empty() ? "" : "  # " + property.unit) + "\n";
    }
    return out;
}

} // namespace musclesim::io
