#include "MillardConfiguration.h"
#include "MuscleRanges.h"

#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/base/PhysicalRange.h"

#include <algorithm>

namespace musclesim::detail {

namespace {

/// OpenSim's smallest damping treated as damped; below it the muscle is undamped (β := 0).
constexpr double kMinimumDamping = 0.001;
/// The undamped model's floors: activation and active force-length must stay away from 0 for
/// f_V = (f_SE / cos φ − f_PE) / (ā f_L) to be defined.
constexpr double kUndampedMinimumActivation = 0.01;
constexpr double kUndampedActiveForceLengthFloor = 0.1;

class Resolver {
public:
    Resolver(const std::string& muscle_name, const MillardMuscleParameters& given)
        : m_name(muscle_name), m_result{given, MillardFormulation::ElasticDamped, {}} {}

    /// Changes `value` to `resolved` (if it differs), recording and logging why.
    void resolve(const char* property, double& value, double resolved, const std::string& reason) {
        if (value == resolved) {
            return;
        }
        const auto& explicit_list = m_result.parameters.explicitly_set;
        const bool is_explicit =
            std::find(explicit_list.begin(), explicit_list.end(), property) != explicit_list.end();
        const std::string message = m_name + ": " + property + " " + formatNumber(value) +
                                    (is_explicit ? " (set explicitly)" : "") + " is used as " +
                                    formatNumber(resolved) + ": " + reason;
        m_result.notes.push_back({property, value, resolved, reason, is_explicit, message});
        value = resolved;
    }

    MillardMuscleParameters& parameters() { return m_result.parameters; }
    ResolvedMillardConfiguration take(MillardFormulation formulation) {
        m_result.formulation = formulation;
        return std::move(m_result);
    }
    const std::string& name() const { return m_name; }

private:
    std::string m_name;
    ResolvedMillardConfiguration m_result;
};

void validateBaseProperties(const char* name, const MillardMuscleParameters& p) {
    requireParameter(p.max_isometric_force > 0.0, name, "max_isometric_force",
                     p.max_isometric_force, "max_isometric_force > 0 N");
    requireParameter(p.tendon_slack_length > 0.0, name, "tendon_slack_length",
                     p.tendon_slack_length, "tendon_slack_length > 0 m");
    requireParameter(p.max_contraction_velocity > 0.0, name, "max_contraction_velocity",
                     p.max_contraction_velocity,
                     "max_contraction_velocity > 0 optimal fiber lengths per second");
    requireParameter(p.max_control >= p.min_control, name, "max_control", p.max_control,
                     "max_control >= min_control = " + formatNumber(p.min_control));
    detail::requireMuscleQuantitiesWithinRanges(name, p.max_isometric_force, p.tendon_slack_length,
                                                p.max_contraction_velocity, p.default_fiber_length);
}

} // namespace

ResolvedMillardConfiguration resolveMillardConfiguration(const std::string& muscle_name,
                                                         const MillardMuscleParameters& given) {
    const char* name = muscle_name.c_str();
    validateBaseProperties(name, given);
    Resolver r(muscle_name, given);
    MillardMuscleParameters& p = r.parameters();

    // 1. Damping switch (negative damping also becomes 0, as in OpenSim).
    const bool damped = p.fiber_damping >= kMinimumDamping;
    if (!damped) {
        r.resolve("fiber_damping", p.fiber_damping, 0.0,
                  "damping below 0.001 selects the undamped formulation");
    }

    // 2. The near-vmax slopes must be clearly positive in every formulation.
    ForceVelocityParameters& fv = p.force_velocity;
    requireParameter(fv.concentric_slope_near_vmax >= kSqrtEpsilon, name,
                     "ForceVelocityCurve.concentric_slope_near_vmax", fv.concentric_slope_near_vmax,
                     "concentric_slope_near_vmax >= 1.49e-8");
    requireParameter(fv.eccentric_slope_near_vmax >= kSqrtEpsilon, name,
                     "ForceVelocityCurve.eccentric_slope_near_vmax", fv.eccentric_slope_near_vmax,
                     "eccentric_slope_near_vmax >= 1.49e-8");

    const double a_min = p.activation.minimum_activation;
    const bool rigid = p.ignore_tendon_compliance;
    if (!rigid && !damped) {
        // 3. Case A: the classic undamped equilibrium model.
        requireParameter(a_min >= kUndampedMinimumActivation, name, "minimum_activation", a_min,
                         "minimum_activation >= 0.01 for the undamped elastic-tendon muscle "
                         "(fiber_damping < 0.001)");
        requireParameter(p.min_control >= a_min, name, "min_control", p.min_control,
                         "min_control >= minimum_activation = " + formatNumber(a_min));
        double& floor = p.active_force_length.minimum_value;
        r.resolve("ActiveForceLengthCurve.minimum_value", floor,
                  std::max(floor, kUndampedActiveForceLengthFloor),
                  "the undamped elastic-tendon muscle needs an active force-length floor of at "
                  "least 0.1");
        r.resolve("ForceVelocityCurve.concentric_slope_at_vmax", fv.concentric_slope_at_vmax,
                  std::max(fv.concentric_slope_at_vmax, 0.5 * fv.concentric_slope_near_vmax),
                  "the undamped muscle needs an invertible force-velocity curve (at least half "
                  "concentric_slope_near_vmax)");
        r.resolve("ForceVelocityCurve.eccentric_slope_at_vmax", fv.eccentric_slope_at_vmax,
                  std::max(fv.eccentric_slope_at_vmax, 0.5 * fv.eccentric_slope_near_vmax),
                  "the undamped muscle needs an invertible force-velocity curve (at least half "
                  "eccentric_slope_near_vmax)");
        return r.take(MillardFormulation::ElasticUndamped);
    }

    // 4. Case B: rigid tendon (any damping) or damped elastic tendon.
    const char* formulation_text =
        rigid ? "the rigid-tendon muscle" : "the damped elastic-tendon muscle";
    double& floor = p.active_force_length.minimum_value;
    r.resolve("ActiveForceLengthCurve.minimum_value", floor, std::min(floor, 0.0),
              std::string(formulation_text) + " uses an active force-length floor of 0");
    r.resolve("ForceVelocityCurve.concentric_slope_at_vmax", fv.concentric_slope_at_vmax,
              std::min(fv.concentric_slope_at_vmax, 0.0),
              std::string(formulation_text) + " uses force-velocity end slopes of 0");
    r.resolve("ForceVelocityCurve.eccentric_slope_at_vmax", fv.eccentric_slope_at_vmax,
              std::min(fv.eccentric_slope_at_vmax, 0.0),
              std::string(formulation_text) + " uses force-velocity end slopes of 0");
    requireParameter(a_min >= 0.0, name, "minimum_activation", a_min, "minimum_activation >= 0");
    requireParameter(p.min_control >= a_min, name, "min_control", p.min_control,
                     "min_control >= minimum_activation = " + formatNumber(a_min));
    return r.take(rigid ? MillardFormulation::RigidTendon : MillardFormulation::ElasticDamped);
}

} // namespace musclesim::detail
