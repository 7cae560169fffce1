#include "musclesim/physics/MillardMuscle.h"

#include "MillardConfiguration.h"
#include "musclesim/physics/NumericConstants.h"
#include "musclesim/physics/ParameterError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace musclesim {

namespace {

/// Newton iterations allowed for the damped fiber-velocity solve (OpenSim's limit).
constexpr int kMaxVelocityIterations = 20;
/// Outer iterations allowed for the initial-equilibrium solve (OpenSim's limit).
constexpr int kMaxEquilibriumIterations = 200;
/// The activation model of a muscle that ignores activation dynamics keeps its own default
/// minimum (OpenSim skips propagating the muscle's, MODEL_SPEC §2 and §15.4).
const ActivationParameters kActivationSubModelDefaults{};

double clamp(double low, double value, double high) {
    return std::min(high, std::max(low, value));
}
double sign(double x) {
    return (x > 0.0) - (x < 0.0);
}

/// The muscle's geometry at one fiber length, shared by the evaluation and the equilibrium solve.
struct FiberGeometry {
    double fiber_length_m;
    double pennation_angle_rad;
    double cos_pennation;
    double sin_pennation;
    double tendon_length_m;
};

FiberGeometry geometryAt(const FixedWidthPennation& pennation, double fiber_length_m,
                         double path_length_m) {
    FiberGeometry g;
    g.fiber_length_m = fiber_length_m;
    g.pennation_angle_rad = pennation.calcPennationAngle(fiber_length_m);
    g.cos_pennation = std::cos(g.pennation_angle_rad);
    g.sin_pennation = std::sin(g.pennation_angle_rad);
    g.tendon_length_m = path_length_m - fiber_length_m * g.cos_pennation;
    return g;
}

} // namespace

const char* toString(MillardFormulation formulation) {
    switch (formulation) {
    case MillardFormulation::ElasticDamped:
        return "elastic_damped";
    case MillardFormulation::ElasticUndamped:
        return "elastic_undamped";
    case MillardFormulation::RigidTendon:
        return "rigid_tendon";
    }
    return "unknown";
}

MillardMuscle::MillardMuscle() : MillardMuscle("muscle", MillardMuscleParameters{}) {}

MillardMuscle::MillardMuscle(std::string name, const MillardMuscleParameters& parameters)
    : MillardMuscle(detail::resolveMillardConfiguration(name, parameters), name) {}

MillardMuscle::MillardMuscle(detail::ResolvedMillardConfiguration&& resolved,
                             const std::string& name)
    : m_name(name), m_parameters(std::move(resolved.parameters)),
      m_formulation(resolved.formulation), m_notes(std::move(resolved.notes)),
      m_activation(m_parameters.ignore_activation_dynamics ? kActivationSubModelDefaults
                                                           : m_parameters.activation),
      m_pennation(m_name.c_str(), m_parameters.optimal_fiber_length,
                  m_parameters.pennation_angle_at_optimal, m_parameters.maximum_pennation_angle),
      m_active_force_length(m_parameters.active_force_length),
      m_force_velocity(m_parameters.force_velocity),
      m_force_velocity_inverse(ForceVelocityInverseCurve::forMuscle(m_parameters.force_velocity)),
      m_fiber_force_length(m_parameters.fiber_force_length),
      m_tendon_force_length(m_parameters.tendon_force_length) {
    const double l_o = m_parameters.optimal_fiber_length;
    m_minimum_fiber_length_m =
        std::max(kSignificantReal,
                 std::max(m_parameters.active_force_length.min_norm_active_fiber_length * l_o,
                          m_pennation.getMinimumFiberLength()));
}

double MillardMuscle::getDefaultActivationState() const {
    return m_activation.clampActivation(m_parameters.default_activation);
}

double MillardMuscle::getDefaultFiberLengthState() const {
    return std::max(m_parameters.default_fiber_length, m_minimum_fiber_length_m);
}

double MillardMuscle::calcUsedActivation(double activation) const {
    return m_activation.clampActivation(activation);
}

MuscleOutputs MillardMuscle::calcOutputs(const MuscleInputs& inputs) const {
    MuscleOutputs outputs;
    calcOutputs(inputs, outputs);
    return outputs;
}

void MillardMuscle::calcOutputs(const MuscleInputs& in, MuscleOutputs& out) const {
    const MillardMuscleParameters& p = m_parameters;
    const double F_o = p.max_isometric_force;
    const double l_o = p.optimal_fiber_length;
    const double l_s = p.tendon_slack_length;
    const double beta = p.fiber_damping;
    const double velocity_scale_mps = l_o * p.max_contraction_velocity;
    const bool rigid = m_formulation == MillardFormulation::RigidTendon;

    // §5 position level.
    const double fiber_length_m =
        rigid ? std::max(m_pennation.calcFiberLengthFromPath(in.path_length_m, l_s),
                         m_minimum_fiber_length_m)
              : std::max(in.fiber_length_m, m_minimum_fiber_length_m);
    const FiberGeometry g = geometryAt(m_pennation, fiber_length_m, in.path_length_m);
    const double l_norm = fiber_length_m / l_o;
    const double lt_norm = g.tendon_length_m / l_s;
    const CurveSlope f_pe = m_fiber_force_length.calcValueAndSlope(l_norm);
    const CurveSlope f_l = m_active_force_length.calcValueAndSlope(l_norm);
    const double a = calcUsedActivation(in.activation);

    out.activation = a;
    out.fiber_length_m = fiber_length_m;
    out.normalized_fiber_length = l_norm;
    out.pennation_angle_rad = g.pennation_angle_rad;
    out.cos_pennation_angle = g.cos_pennation;
    out.fiber_length_along_tendon_m = fiber_length_m * g.cos_pennation;
    out.tendon_length_m = g.tendon_length_m;
    out.normalized_tendon_length = lt_norm;
    out.tendon_strain = lt_norm - 1.0;
    out.active_force_length_multiplier = f_l.value;
    out.passive_force_multiplier = f_pe.value;

    // §6 velocity level.
    double f_se = std::numeric_limits<double>::quiet_NaN();
    double k_t = std::numeric_limits<double>::infinity();
    if (!rigid) {
        const CurveSlope tendon = m_tendon_force_length.calcValueAndSlope(lt_norm);
        f_se = tendon.value;
        k_t = tendon.first_derivative * F_o / l_s;
    }
    double v_norm = 0.0;
    double f_v = 1.0;
    switch (m_formulation) {
    case MillardFormulation::RigidTendon:
        if (!(g.tendon_length_m < l_s - kSignificantReal)) { // a buckled tendon: fiber at rest
            v_norm = in.path_lengthening_speed_mps * g.cos_pennation / velocity_scale_mps;
            f_v = m_force_velocity.calcValue(v_norm);
        }
        break;
    case MillardFormulation::ElasticUndamped: {
        if (!(g.cos_pennation > kSignificantReal) || !(a > kSignificantReal) ||
            !(f_l.value > kSignificantReal)) {
            throw MuscleSolveError(m_name +
                                   ": the undamped fiber velocity is undefined (cos "
                                   "pennation " +
                                   formatNumber(g.cos_pennation) + ", activation " +
                                   formatNumber(a) + ", active force-length " +
                                   formatNumber(f_l.value) + ")");
        }
        f_v = (f_se / g.cos_pennation - f_pe.value) / (a * f_l.value);
        v_norm = m_force_velocity_inverse.calcValue(f_v);
        break;
    }
    case MillardFormulation::ElasticDamped: {
        // Newton on ṽ for R(ṽ) = F_o (ā f_L f_V(ṽ) + f_PE + β ṽ) cos φ − F_o f_SE = 0, seeded
        // with the undamped answer (floored so it is always defined), as OpenSim does.
        const double tolerance_N = std::max(1e-10 * F_o, 100.0 * kSignificantReal);
        const double f_seed = (f_se / std::max(g.cos_pennation, 0.01) - f_pe.value) /
                              (std::max(a, 0.01) * std::max(f_l.value, 0.01));
        v_norm = clamp(-1.0, m_force_velocity_inverse.calcValue(f_seed), 1.0);
        double residual_N = 1e10;
        for (int it = 0; it < kMaxVelocityIterations && std::abs(residual_N) > tolerance_N; ++it) {
            const CurveSlope fv = m_force_velocity.calcValueAndSlope(v_norm);
            f_v = fv.value;
            residual_N =
                F_o * (a * f_l.value * fv.value + f_pe.value + beta * v_norm) * g.cos_pennation -
                F_o * f_se;
            const double slope_N =
                F_o * (a * f_l.value * fv.first_derivative + beta) * g.cos_pennation;
            if (std::abs(residual_N) > tolerance_N) {
                // slope >= F_o β cos φ > 0 with β >= 0.001: never flat (OpenSim's random nudge
                // for a flat slope is unreachable and not reproduced).
                v_norm -= residual_N / slope_N;
            }
        }
        if (!(std::abs(residual_N) <= tolerance_N)) {
            throw MuscleSolveError(m_name +
                                   ": fiber-velocity Newton did not converge in 20 "
                                   "iterations (residual " +
                                   formatNumber(residual_N) + " N, activation " + formatNumber(a) +
                                   ", fiber length " + formatNumber(fiber_length_m) + " m)");
        }
        break;
    }
    }

    // §6.4 derived velocities and the minimum-length clamp.
    double v_mps = v_norm * velocity_scale_mps;
    double phi_dot =
        m_pennation.calcPennationAngularVelocity(fiber_length_m, v_mps, g.pennation_angle_rad);
    double v_at = v_mps * g.cos_pennation - fiber_length_m * g.sin_pennation * phi_dot;
    double v_t = rigid ? 0.0
                       : in.path_lengthening_speed_mps - v_mps * g.cos_pennation +
                             fiber_length_m * g.sin_pennation * phi_dot;
    const bool clamped = (fiber_length_m <= m_minimum_fiber_length_m && v_mps <= 0.0) ||
                         fiber_length_m < m_minimum_fiber_length_m;
    if (clamped) {
        v_mps = v_norm = v_at = phi_dot = 0.0;
        v_t = in.path_lengthening_speed_mps;
        f_v = 1.0;
    }
    out.force_velocity_multiplier = f_v;
    out.fiber_velocity_mps = v_mps;
    out.normalized_fiber_velocity = v_norm;
    out.fiber_velocity_along_tendon_mps = v_at;
    out.tendon_velocity_mps = v_t;
    out.normalized_tendon_velocity = v_t / l_s;
    out.pennation_angular_velocity_radps = phi_dot;
    out.clamped = clamped;
    out.fiber_length_derivative_mps = rigid ? 0.0 : v_mps;

    // §7 forces, stiffnesses, powers.
    if (!(fiber_length_m > kSignificantReal) || !(g.cos_pennation > kSignificantReal)) {
        throw MuscleSolveError(m_name + ": fiber length " + formatNumber(fiber_length_m) +
                               " m or cos(pennation) " + formatNumber(g.cos_pennation) +
                               " is not positive");
    }
    if (clamped) {
        out.active_fiber_force_N = out.passive_fiber_elastic_force_N = 0.0;
        out.passive_fiber_damping_force_N = out.passive_fiber_force_N = 0.0;
        out.fiber_force_N = out.fiber_force_along_tendon_N = 0.0;
        out.fiber_stiffness_Npm = out.fiber_stiffness_along_tendon_Npm = 0.0;
        k_t = 0.0;
    } else {
        double f_act = F_o * (a * f_l.value * f_v);
        double f_pe_N = F_o * f_pe.value;
        double f_d = F_o * beta * v_norm;
        double f_pas = f_pe_N + f_d;
        double f_m = f_act + f_pas;
        if (rigid && f_m < 0.0) { // the damping force saturates: a fiber never pushes
            f_m = 0.0;
            f_d = -f_act - f_pe_N;
            f_pas = f_pe_N + f_d;
        }
        out.active_fiber_force_N = f_act;
        out.passive_fiber_elastic_force_N = f_pe_N;
        out.passive_fiber_damping_force_N = f_d;
        out.passive_fiber_force_N = f_pas;
        out.fiber_force_N = f_m;
        out.fiber_force_along_tendon_N = f_m * g.cos_pennation;
        const double dphi_dl = m_pennation.calcPennationAngleLengthDerivative(fiber_length_m);
        const double k_m =
            F_o * (a * f_l.first_derivative / l_o * f_v + f_pe.first_derivative / l_o);
        const double dfmat_dl = k_m * g.cos_pennation - f_m * g.sin_pennation * dphi_dl;
        const double dlat_dl = g.cos_pennation - fiber_length_m * g.sin_pennation * dphi_dl;
        out.fiber_stiffness_Npm = k_m;
        out.fiber_stiffness_along_tendon_Npm = dfmat_dl / dlat_dl;
    }
    out.tendon_stiffness_Npm = k_t;
    out.tendon_force_multiplier = rigid ? out.fiber_force_along_tendon_N / F_o : f_se;
    out.tendon_force_N = rigid ? out.fiber_force_along_tendon_N : F_o * f_se;
    out.equilibrium_residual_N = out.fiber_force_along_tendon_N - out.tendon_force_N;

    out.fiber_active_power_W =
        -(out.active_fiber_force_N + out.passive_fiber_damping_force_N) * v_mps;
    out.fiber_passive_power_W = -out.passive_fiber_elastic_force_N * v_mps;
    out.tendon_power_W = -out.tendon_force_N * v_t;
    out.muscle_power_W = -in.path_lengthening_speed_mps * out.tendon_force_N;
    const double k_mat = out.fiber_stiffness_along_tendon_Npm;
    if (rigid) {
        out.muscle_stiffness_Npm = k_mat;
    } else {
        out.muscle_stiffness_Npm =
            std::abs(k_mat * k_t) > 0.0 && std::abs(k_mat + k_t) > kSignificantReal
                ? k_mat * k_t / (k_mat + k_t)
                : 0.0;
    }
}

EquilibriumResult MillardMuscle::calcInitialEquilibrium(double activation,
                                                        double path_length_m) const {
    if (m_formulation == MillardFormulation::RigidTendon) {
        return {EquilibriumResult::Status::RigidTendon, 0.0, 0.0, 0.0, 0, false};
    }
    if (!std::isfinite(activation) || !std::isfinite(path_length_m)) {
        throw MuscleCannotEquilibrateError(m_name + ": initial equilibrium asked at activation " +
                                           formatNumber(activation) + " and path length " +
                                           formatNumber(path_length_m) + " m");
    }
    const MillardMuscleParameters& p = m_parameters;
    const double F_o = p.max_isometric_force;
    const double l_o = p.optimal_fiber_length;
    const double l_s = p.tendon_slack_length;
    const double a = calcUsedActivation(activation);
    const double tolerance_N = std::max(1e-8 * F_o, 10.0 * kSignificantReal);
    const double l_min = m_minimum_fiber_length_m;

    // The static residual E(l) = F_o (ā f_L + f_PE) cos φ − F_o f_SE, with f_V = 1, no damping.
    struct Evaluation {
        FiberGeometry g;
        double fiber_force_N;
        double residual_N;
    };
    auto evaluate = [&](double fiber_length_m) {
        Evaluation e;
        e.g = geometryAt(m_pennation, fiber_length_m, path_length_m);
        const double l_norm = fiber_length_m / l_o;
        e.fiber_force_N = F_o * (a * m_active_force_length.calcValue(l_norm) +
                                 m_fiber_force_length.calcValue(l_norm));
        e.residual_N = e.fiber_force_N * e.g.cos_pennation -
                       F_o * m_tendon_force_length.calcValue(e.g.tendon_length_m / l_s);
        return e;
    };
    // dE/dl from the fiber and tendon stiffnesses along the tendon.
    auto residualSlope = [&](const Evaluation& e) {
        const double l = e.g.fiber_length_m;
        const double l_norm = l / l_o;
        const double dphi_dl = m_pennation.calcPennationAngleLengthDerivative(l);
        const double k_m = F_o *
                           (a * m_active_force_length.calcDerivative(l_norm, 1) +
                            m_fiber_force_length.calcDerivative(l_norm, 1)) /
                           l_o;
        const double dfmat =
            k_m * e.g.cos_pennation - e.fiber_force_N * e.g.sin_pennation * dphi_dl;
        const double dft = m_tendon_force_length.calcDerivative(e.g.tendon_length_m / l_s, 1) *
                           F_o / l_s * (l * e.g.sin_pennation * dphi_dl - e.g.cos_pennation);
        return dfmat - dft;
    };

    // Initial guess: the fiber length that stretches the tendon by 1%.
    double l = std::max(m_pennation.calcFiberLengthFromPath(path_length_m, 1.01 * l_s), l_min);
    Evaluation e = evaluate(l);
    double slope = residualSlope(e);
    double previous_residual = e.residual_N;
    double previous_l = l;
    int it = 0;
    while (std::abs(e.residual_N) > tolerance_N && it < kMaxEquilibriumIterations) {
        // Backtracking line search on the Newton step: h = 1, 1/2, ..., 2^-26.
        double h = 1.0;
        do {
            const double step = -h * previous_residual / slope;
            if (std::abs(step) > kSignificantReal) {
                l = previous_l + step;
            } else {
                l = previous_l - sign(step) * kSqrtEpsilon; // a vanishing step: nudge and stop
                h = 0.0;
            }
            l = std::max(l, l_min);
            e = evaluate(l);
            if (h <= kSqrtEpsilon) {
                break;
            }
            h *= 0.5;
        } while (std::abs(e.residual_N) >= std::abs(previous_residual));
        previous_residual = e.residual_N;
        previous_l = l;
        slope = residualSlope(e);
        ++it;
    }

    if (std::abs(e.residual_N) < tolerance_N) {
        const double solution = std::max(l, l_min);
        return {EquilibriumResult::Status::Converged,
                solution,
                F_o * m_tendon_force_length.calcValue(e.g.tendon_length_m / l_s),
                e.residual_N,
                it,
                false};
    }
    if (l <= l_min) {
        const Evaluation at_bound = evaluate(l_min);
        return {EquilibriumResult::Status::FiberAtMinimumLength,
                l_min,
                F_o * m_tendon_force_length.calcValue(at_bound.g.tendon_length_m / l_s),
                at_bound.residual_N,
                it,
                false};
    }
    // OpenSim would give up here (MuscleCannotEquilibrate). musclesim brackets the root instead:
    // at the fiber length that leaves the tendon just slack, E >= 0 (no tendon force); at l_min
    // E <= 0 unless the fiber out-pulls the tendon even there, in which case the fiber rests at
    // its minimum length. Bisection on that bracket always ends.
    const double l_slack = m_pennation.calcFiberLengthFromPath(path_length_m, l_s);
    const Evaluation at_min = evaluate(l_min);
    if (!(l_slack > l_min) || at_min.residual_N >= 0.0) {
        return {EquilibriumResult::Status::FiberAtMinimumLength,
                l_min,
                F_o * m_tendon_force_length.calcValue(at_min.g.tendon_length_m / l_s),
                at_min.residual_N,
                it,
                true};
    }
    double lo = l_min, hi = l_slack;
    Evaluation mid = at_min;
    for (int k = 0; k < 200 && hi - lo > kEpsilon * hi; ++k, ++it) {
        mid = evaluate(0.5 * (lo + hi));
        if (std::abs(mid.residual_N) < tolerance_N) {
            break;
        }
        (mid.residual_N < 0.0 ? lo : hi) = mid.g.fiber_length_m;
    }
    // The bracket narrowed to rounding without the residual vanishing: a jump, not a root.
    if (!(std::abs(mid.residual_N) < tolerance_N)) {
        throw MuscleCannotEquilibrateError(
            m_name + ": the initial equilibrium has no root between the minimum fiber length " +
            formatNumber(l_min) + " m and the slack-tendon length " + formatNumber(l_slack) +
            " m (residual " + formatNumber(mid.residual_N) + " N at fiber length " +
            formatNumber(mid.g.fiber_length_m) + " m, activation " + formatNumber(a) + ")");
    }
    return {EquilibriumResult::Status::Converged,
            mid.g.fiber_length_m,
            F_o * m_tendon_force_length.calcValue(mid.g.tendon_length_m / l_s),
            mid.residual_N,
            it,
            true};
}

double MillardMuscle::calcPotentialEnergy(double fiber_length_m, double path_length_m) const {
    const MillardMuscleParameters& p = m_parameters;
    const bool rigid = m_formulation == MillardFormulation::RigidTendon;
    const double l =
        rigid ? std::max(m_pennation.calcFiberLengthFromPath(path_length_m, p.tendon_slack_length),
                         m_minimum_fiber_length_m)
              : std::max(fiber_length_m, m_minimum_fiber_length_m);
    const FiberGeometry g = geometryAt(m_pennation, l, path_length_m);
    double energy_J = p.max_isometric_force * p.optimal_fiber_length *
                      m_fiber_force_length.calcIntegral(l / p.optimal_fiber_length);
    if (!rigid) {
        energy_J += p.max_isometric_force * p.tendon_slack_length *
                    m_tendon_force_length.calcIntegral(g.tendon_length_m / p.tendon_slack_length);
    }
    return energy_J;
}

} // namespace musclesim
