#include "musclesim/physics/thelen/ThelenMuscle.h"

#include "../MuscleRanges.h"
#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/base/PhysicalRange.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace musclesim {

namespace {

/// OpenSim's Thelen2003Muscle requires a_min >= 0.01: the fiber velocity divides by a f_L.
constexpr double kLowestMinimumActivation = 0.01;

/// Checks `p` in the order OpenSim's extendFinalizeFromProperties does, then the physical
/// ranges, and returns it; the members built from it then cannot throw but for the pennation
/// and activation models, which OpenSim checks last too.
const ThelenMuscleParameters& validated(const std::string& muscle,
                                        const ThelenMuscleParameters& p) {
    const char* name = muscle.c_str();
    requireParameter(p.FmaxTendonStrain > 0.0, name, "FmaxTendonStrain", p.FmaxTendonStrain,
                     "FmaxTendonStrain > 0");
    requireParameter(p.FmaxMuscleStrain > 0.0, name, "FmaxMuscleStrain", p.FmaxMuscleStrain,
                     "FmaxMuscleStrain > 0");
    requireParameter(p.KshapeActive > 0.0, name, "KshapeActive", p.KshapeActive,
                     "KshapeActive > 0");
    requireParameter(p.KshapePassive > 0.0, name, "KshapePassive", p.KshapePassive,
                     "KshapePassive > 0");
    const ThelenForceVelocityParameters& fv = p.force_velocity;
    requireParameter(fv.Af > 0.0, name, "Af", fv.Af, "Af > 0");
    requireParameter(fv.Flen > 1.0, name, "Flen", fv.Flen, "Flen > 1");
    requireParameter(fv.fv_linear_extrap_threshold > 1.0 / fv.Flen, name,
                     "fv_linear_extrap_threshold", fv.fv_linear_extrap_threshold,
                     "fv_linear_extrap_threshold > 1/Flen = " + formatNumber(1.0 / fv.Flen));
    const double a_min = p.activation.minimum_activation;
    requireParameter(a_min >= kLowestMinimumActivation, name, "minimum_activation", a_min,
                     "minimum_activation >= 0.01");
    requireParameter(p.min_control >= a_min, name, "min_control", p.min_control,
                     "min_control >= minimum_activation = " + formatNumber(a_min));
    requireParameter(p.max_control >= p.min_control, name, "max_control", p.max_control,
                     "max_control >= min_control = " + formatNumber(p.min_control));
    // Beyond OpenSim's checks: values no muscle has, where the equations leave a double's range.
    detail::requireMuscleQuantitiesWithinRanges(name, p.max_isometric_force, p.tendon_slack_length,
                                                p.max_contraction_velocity, p.default_fiber_length);
    requireWithin(kCurveConstantRange, name, "FmaxTendonStrain", p.FmaxTendonStrain);
    requireWithin(kCurveConstantRange, name, "FmaxMuscleStrain", p.FmaxMuscleStrain);
    requireWithin(kCurveConstantRange, name, "KshapeActive", p.KshapeActive);
    requireWithin(kCurveConstantRange, name, "KshapePassive", p.KshapePassive);
    requireWithin(kCurveConstantRange, name, "Af", fv.Af);
    requireWithin(kLengtheningForceRange, name, "Flen", fv.Flen);
    requireWithin(kLengtheningForceRange, name, "fv_linear_extrap_threshold",
                  fv.fv_linear_extrap_threshold);
    requireWithin(kTimeConstantRange, name, "activation_time_constant",
                  p.activation.activation_time_constant_s);
    requireWithin(kTimeConstantRange, name, "deactivation_time_constant",
                  p.activation.deactivation_time_constant_s);
    return p;
}

/// The fiber's equilibrium quantities at one trial length, as computeInitialFiberEquilibrium
/// updates them step by step (docs/PHYSICS.md §14.3): each function below is one of its steps,
/// named as the documentation names them.
class EquilibriumIterate {
public:
    EquilibriumIterate(const ThelenMuscle& muscle, double activation, double path_length_m,
                       double path_lengthening_speed_mps, double tolerance_N)
        : m_muscle(muscle), m_p(muscle.getParameters()), m_activation(activation),
          m_path_length_m(path_length_m), m_path_speed_mps(path_lengthening_speed_mps),
          m_tolerance_N(tolerance_N) {}

    double fiber_length_m = 0.0;
    double error_N = 0.0;

    void position() {
        m_phi = m_muscle.getPennation().calcPennationAngle(fiber_length_m);
        m_cos_phi = std::cos(m_phi);
        m_tendon_length_m = m_path_length_m - fiber_length_m * m_cos_phi;
        m_normalized_fiber_length = fiber_length_m / m_p.optimal_fiber_length;
        m_normalized_tendon_length = m_tendon_length_m / m_p.tendon_slack_length;
    }
    void multipliers() {
        m_fse = m_muscle.getTendonForceLengthCurve().calcValue(m_normalized_tendon_length);
        m_fal = m_muscle.getActiveForceLengthCurve().calcValue(m_normalized_fiber_length);
        m_fpe = m_muscle.getFiberForceLengthCurve().calcValue(m_normalized_fiber_length);
    }
    void error() {
        m_fiber_force_N = (m_activation * m_fal * m_fv + m_fpe) * m_p.max_isometric_force;
        const double along_tendon_N = m_fiber_force_N * m_cos_phi;
        const double tendon_force_N = m_fse * m_p.max_isometric_force;
        error_N = along_tendon_N - tendon_force_N;
    }
    void partials() {
        const double fiso = m_p.max_isometric_force;
        const double ofl = m_p.optimal_fiber_length;
        const double tsl = m_p.tendon_slack_length;
        const double l = fiber_length_m;
        const double h = m_muscle.getPennation().getParallelogramHeight();
        const double dfal =
            m_muscle.getActiveForceLengthCurve().calcDerivative(m_normalized_fiber_length);
        const double dfpe =
            m_muscle.getFiberForceLengthCurve().calcDerivative(m_normalized_fiber_length);
        const double dFm_dlce = ((m_activation * m_fv) * dfal + dfpe) * fiso * (1.0 / ofl);
        const double dcos_dlce = h * h / (l * l * l * std::pow(1.0 - h * h / (l * l), 0.5));
        m_dFmAT_dlce = dFm_dlce * m_cos_phi + m_fiber_force_N * dcos_dlce;
        m_dFmAT_dlceAT = m_dFmAT_dlce * m_cos_phi;
        const double dfse =
            m_muscle.getTendonForceLengthCurve().calcDerivative(m_tendon_length_m / tsl);
        m_dFt_dtl = dfse * fiso / tsl;
        const double dphi_dlce = -h / (l * l * std::sqrt(1.0 - (h / l) * (h / l)));
        const double dtl_dlce = -std::cos(m_phi) + l * std::sin(m_phi) * dphi_dlce;
        const double dfse_at =
            m_muscle.getTendonForceLengthCurve().calcDerivative(m_normalized_tendon_length);
        m_dFt_dlce = dfse_at * dtl_dlce * fiso / tsl;
    }
    void velocity() {
        const double series = m_dFmAT_dlceAT + m_dFt_dtl;
        const double tendon_velocity_mps =
            (std::abs(series) > kSignificantReal && m_tendon_length_m > m_p.tendon_slack_length)
                ? m_dFmAT_dlceAT / series * m_path_speed_mps
                : m_path_speed_mps;
        const double fiber_velocity_mps = (m_path_speed_mps - tendon_velocity_mps) * m_cos_phi;
        const double normalized =
            fiber_velocity_mps / (m_p.max_contraction_velocity * m_p.optimal_fiber_length);
        // OpenSim passes its force tolerance as the velocity tolerance.
        m_fv = m_muscle.getForceVelocity().calcForceVelocityMultiplier(
            m_activation, m_fal, normalized, m_tolerance_N, 100);
    }
    /// The Newton step's denominator ∂(error)/∂l.
    double slope() const { return m_dFmAT_dlce - m_dFt_dlce; }
    void resetForceVelocity() { m_fv = 1.0; }
    void resetFiberForce() { m_fiber_force_N = 0.0; }
    double tendonForce() const { return m_fse * m_p.max_isometric_force; }

private:
    const ThelenMuscle& m_muscle;
    const ThelenMuscleParameters& m_p;
    double m_activation;
    double m_path_length_m;
    double m_path_speed_mps;
    double m_tolerance_N;
    double m_phi = 0.0;
    double m_cos_phi = 1.0;
    double m_tendon_length_m = 0.0;
    double m_normalized_fiber_length = 0.0;
    double m_normalized_tendon_length = 0.0;
    double m_fse = 0.0;
    double m_fal = 0.0;
    double m_fpe = 0.0;
    double m_fv = 1.0;
    double m_fiber_force_N = 0.0;
    double m_dFmAT_dlce = 0.0;
    double m_dFmAT_dlceAT = 0.0;
    double m_dFt_dtl = 0.0;
    double m_dFt_dlce = 0.0;
};

double signOf(double x) {
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
} // 0 for NaN, as SimTK

} // namespace

ThelenMuscle::ThelenMuscle() : ThelenMuscle("Thelen2003Muscle", ThelenMuscleParameters{}) {}

ThelenMuscle::ThelenMuscle(std::string name, const ThelenMuscleParameters& parameters)
    : m_name(std::move(name)), m_parameters(validated(m_name, parameters)),
      m_activation(parameters.activation),
      m_pennation(m_name.c_str(), parameters.optimal_fiber_length,
                  parameters.pennation_angle_at_optimal, parameters.maximum_pennation_angle),
      m_active(parameters.KshapeActive),
      m_passive(parameters.FmaxMuscleStrain, parameters.KshapePassive),
      m_tendon(parameters.FmaxTendonStrain), m_force_velocity(parameters.force_velocity) {}

std::unique_ptr<MuscleModel> ThelenMuscle::clone() const {
    return std::make_unique<ThelenMuscle>(*this);
}

MuscleScales ThelenMuscle::getScales() const {
    return {m_parameters.optimal_fiber_length, m_parameters.max_contraction_velocity,
            m_parameters.max_isometric_force};
}

MuscleOutputs ThelenMuscle::calcOutputs(const MuscleInputs& inputs) const {
    MuscleOutputs outputs;
    calcOutputs(inputs, outputs);
    return outputs;
}

void ThelenMuscle::calcOutputs(const MuscleInputs& in, MuscleOutputs& out) const {
    const ThelenMuscleParameters& p = m_parameters;
    const double fiso = p.max_isometric_force;
    const double ofl = p.optimal_fiber_length;
    const double tsl = p.tendon_slack_length;
    const double a = m_activation.clampActivation(in.activation);

    // Length (OpenSim's calcMuscleLengthInfo).
    const double lmin = getMinimumFiberLength();
    const double l = std::max(lmin, in.fiber_length_m);
    const double lceN = l / ofl;
    const double phi = m_pennation.calcPennationAngle(l);
    const double cos_phi = std::cos(phi);
    const double sin_phi = std::sin(phi);
    const double tl = in.path_length_m - l * cos_phi;
    const double tlN = tl / tsl;
    const double fpe = m_passive.calcValue(lceN);
    const double fal = m_active.calcValue(lceN);

    // Velocity (calcFiberVelocityInfo): the active force equilibrium requires, then the
    // velocity Thelen's relation gives it.
    const double dL = in.path_lengthening_speed_mps;
    const double fse = m_tendon.calcValue(tl / tsl);
    const double afalfv = fse / cos_phi - fpe;
    double fv = afalfv / (a * fal);
    double dlceN = m_force_velocity.calcNormalizedFiberVelocity(a, fal, afalfv);
    double dl = dlceN * p.max_contraction_velocity * ofl;
    // A pennated fiber is never shorter than l_min > 0 (the pennation's bound): l > 0 here.
    double dphi = m_pennation.isPennated() ? -(dl / l) * std::tan(phi) : 0.0;
    double dlAT = dl * cos_phi - l * sin_phi * dphi;
    double dtl = dL - dl * cos_phi + l * sin_phi * dphi;
    // OpenSim tests the raw state, not the clamped length, and only a shortening fiber.
    const bool clamped = in.fiber_length_m <= lmin && dlceN <= 0.0;
    if (clamped) {
        dl = dlAT = dlceN = dphi = 0.0;
        dtl = dL;
        fv = 1.0;
    }

    // Dynamics (calcMuscleDynamicsInfo).
    double active_N = 0.0;
    double fiber_N = 0.0;
    double fiber_stiffness = 0.0;
    double fiber_stiffness_along_tendon = 0.0;
    double tendon_stiffness = 0.0;
    if (!clamped) {
        active_N = (a * fal * fv) * fiso;
        fiber_N = (a * fal * fv + fpe) * fiso;
        const double dFm_dlce =
            ((a * fv) * m_active.calcDerivative(lceN) + m_passive.calcDerivative(lceN)) * fiso *
            (1.0 / ofl);
        const double h = m_pennation.getParallelogramHeight();
        const double dcos_dlce = h * h / (l * l * l * std::pow(1.0 - h * h / (l * l), 0.5));
        const double dFmAT_dlce = dFm_dlce * cos_phi + fiber_N * dcos_dlce;
        fiber_stiffness = dFm_dlce;
        fiber_stiffness_along_tendon = dFmAT_dlce * cos_phi;
        tendon_stiffness = m_tendon.calcDerivative(tl / tsl) * (fiso / tsl);
    }
    const double passive_N = fpe * fiso;
    const double tendon_N = fse * fiso;

    out.activation = a;
    out.fiber_length_m = l;
    out.normalized_fiber_length = lceN;
    out.pennation_angle_rad = phi;
    out.cos_pennation_angle = cos_phi;
    out.fiber_length_along_tendon_m = l * cos_phi;
    out.tendon_length_m = tl;
    out.normalized_tendon_length = tlN;
    out.tendon_strain = tlN - 1.0;
    out.active_force_length_multiplier = fal;
    out.passive_force_multiplier = fpe;
    out.force_velocity_multiplier = fv;
    out.fiber_velocity_mps = dl;
    out.normalized_fiber_velocity = dlceN;
    out.fiber_velocity_along_tendon_mps = dlAT;
    out.tendon_velocity_mps = dtl;
    out.normalized_tendon_velocity = dtl / tsl;
    out.pennation_angular_velocity_radps = dphi;
    out.active_fiber_force_N = active_N;
    out.passive_fiber_elastic_force_N = passive_N;
    out.passive_fiber_damping_force_N = 0.0;
    out.passive_fiber_force_N = passive_N;
    out.fiber_force_N = fiber_N;
    out.fiber_force_along_tendon_N = fiber_N * cos_phi;
    out.tendon_force_multiplier = fse;
    out.tendon_force_N = tendon_N;
    out.fiber_stiffness_Npm = fiber_stiffness;
    out.fiber_stiffness_along_tendon_Npm = fiber_stiffness_along_tendon;
    out.tendon_stiffness_Npm = tendon_stiffness;
    const double product = fiber_stiffness_along_tendon * tendon_stiffness;
    const double sum = fiber_stiffness_along_tendon + tendon_stiffness;
    out.muscle_stiffness_Npm =
        (std::abs(product) > 0.0 && std::abs(sum) > kSignificantReal) ? product / sum : 0.0;
    out.fiber_active_power_W = -active_N * dl;
    out.fiber_passive_power_W = -(passive_N * dl);
    out.tendon_power_W = -(tendon_N * dtl);
    out.muscle_power_W = -dL * tendon_N;
    out.fiber_length_derivative_mps = dl;
    out.equilibrium_residual_N = fiber_N * cos_phi - tendon_N;
    out.clamped = clamped;
}

EquilibriumResult ThelenMuscle::calcEquilibrium(double activation_state, double path_length_m,
                                                double path_lengthening_speed_mps) const {
    if (!std::isfinite(activation_state) || !std::isfinite(path_length_m) ||
        !std::isfinite(path_lengthening_speed_mps)) {
        throw MuscleCannotEquilibrateError(m_name + ": cannot equilibrate at activation " +
                                           formatNumber(activation_state) + ", path length " +
                                           formatNumber(path_length_m) + " m, lengthening speed " +
                                           formatNumber(path_lengthening_speed_mps) + " m/s");
    }
    const ThelenMuscleParameters& p = m_parameters;
    const double activation = m_activation.clampActivation(activation_state);
    const double tolerance_N = std::max(1e-8 * p.max_isometric_force, 10.0 * kSignificantReal);
    constexpr int kMaxIterations = 20;
    const double lmin = getMinimumFiberLength();

    EquilibriumIterate x(*this, activation, path_length_m, path_lengthening_speed_mps, tolerance_N);
    int iterations = 0;
    try {
        // The start: the tendon 1 % beyond slack, the fiber at rest.
        x.fiber_length_m =
            m_pennation.calcFiberLengthFromPath(path_length_m, 1.01 * p.tendon_slack_length);
        x.resetFiberForce();
        x.position();
        x.multipliers();
        x.resetForceVelocity();
        x.partials();
        x.velocity();
        x.error();
        x.partials();
        double previous_error_N = x.error_N;
        double previous_length_m = x.fiber_length_m;
        // A damped Newton on the fiber length, f_V held within an iteration.
        while (std::abs(x.error_N) > tolerance_N && iterations < kMaxIterations) {
            const double slope = x.slope();
            double damping = 1.0;
            while (std::abs(x.error_N) >= std::abs(previous_error_N)) {
                const double step = -damping * previous_error_N / slope;
                if (std::abs(step) > kSignificantReal) {
                    x.fiber_length_m = previous_length_m + step;
                } else {
                    x.fiber_length_m = previous_length_m - signOf(step) * kSqrtEpsilon;
                    damping = 0.0;
                }
                if (x.fiber_length_m < lmin) {
                    x.fiber_length_m = lmin;
                }
                x.position();
                x.multipliers();
                x.error();
                if (damping <= kSqrtEpsilon) {
                    break;
                }
                damping = damping / 2.0;
            }
            previous_error_N = x.error_N;
            previous_length_m = x.fiber_length_m;
            x.partials();
            x.velocity();
            ++iterations;
        }
    } catch (const std::exception& e) {
        throw MuscleCannotEquilibrateError(m_name + ": cannot equilibrate: " + e.what());
    }

    if (std::abs(x.error_N) < tolerance_N) {
        return {EquilibriumResult::Status::Converged,
                x.fiber_length_m,
                x.tendonForce(),
                x.error_N,
                iterations,
                false};
    }
    if (x.fiber_length_m <= lmin) {
        x.fiber_length_m = lmin;
        x.position();
        x.multipliers();
        return {EquilibriumResult::Status::FiberAtMinimumLength,
                lmin,
                x.tendonForce(),
                x.error_N,
                iterations,
                false};
    }
    throw MuscleCannotEquilibrateError(
        m_name +
        ": the fiber equilibrium did not converge (OpenSim's MuscleCannotEquilibrate): "
        "residual " +
        formatNumber(x.error_N) + " N, tolerance " + formatNumber(tolerance_N) + " N, after " +
        std::to_string(kMaxIterations) + " iterations, at activation " + formatNumber(activation) +
        " and path length " + formatNumber(path_length_m) + " m");
}

double ThelenMuscle::calcPotentialEnergy(double fiber_length_m, double path_length_m) const {
    const ThelenMuscleParameters& p = m_parameters;
    const double fiso = p.max_isometric_force;
    const double ofl = p.optimal_fiber_length;
    const double tsl = p.tendon_slack_length;
    const double l = std::max(getMinimumFiberLength(), fiber_length_m);
    const double tl = path_length_m - l * std::cos(m_pennation.calcPennationAngle(l));

    // The fiber: the integral of F_o f_PE from l_o (OpenSim 4.5.2 passes the length in metres
    // where it means the normalized length, so its output is 0 below 1 m; this is the integral).
    double fiber_J = 0.0;
    if (l > ofl) {
        const double e0 = p.FmaxMuscleStrain;
        const double kpe = p.KshapePassive;
        const auto integral = [&](double length) {
            return (fiso / (std::exp(kpe) - 1.0)) *
                   ((ofl * e0 / kpe) * std::exp((kpe / e0) * (length / ofl - 1.0)) - length);
        };
        fiber_J = integral(l) - integral(ofl);
    }

    // The tendon: the toe's integral to x_toe, then the line's.
    double tendon_J = 0.0;
    const double strain = tl / tsl - 1.0;
    if (strain > 0.0) {
        constexpr double kToeEndForce = 0.33;
        const double e3 = std::exp(3.0);
        const double toe_strain = m_tendon.getToeEndStrain();
        const double k_lin = m_tendon.getLinearStiffness();
        const auto toe = [&](double length) {
            return (fiso * kToeEndForce / (e3 - 1.0)) *
                   ((tsl * toe_strain / 3.0) * std::exp(3.0 * (length - tsl) / (tsl * toe_strain)) -
                    length);
        };
        const auto line = [&](double length) {
            return 0.5 * fiso * k_lin * length * length / tsl +
                   fiso * length * (k_lin * (-1.0 - toe_strain) + kToeEndForce);
        };
        const double toe_end_m = (toe_strain + 1.0) * tsl;
        tendon_J = strain > toe_strain ? (toe(toe_end_m) - toe(tsl)) + (line(tl) - line(toe_end_m))
                                       : toe(tl) - toe(tsl);
    }
    return fiber_J + tendon_J;
}

} // namespace musclesim
