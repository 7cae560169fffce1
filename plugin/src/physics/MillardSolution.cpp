#include "MillardSolution.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/NumericConstants.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace musclesim::detail {

namespace {

/// Newton iterations allowed for the damped fiber-velocity solve (OpenSim's limit).
constexpr int kMaxVelocityIterations = 20;

double clamp(double low, double value, double high) {
    return std::min(high, std::max(low, value));
}

} // namespace

FiberGeometry calcFiberGeometry(const FixedWidthPennation& pennation, double fiber_length_m,
                                double path_length_m) {
    FiberGeometry g;
    g.fiber_length_m = fiber_length_m;
    g.pennation_angle_rad = pennation.calcPennationAngle(fiber_length_m);
    g.cos_pennation = std::cos(g.pennation_angle_rad);
    g.sin_pennation = std::sin(g.pennation_angle_rad);
    g.tendon_length_m = path_length_m - fiber_length_m * g.cos_pennation;
    return g;
}

MillardPositionLevel calcPositionLevel(const MillardMuscle& muscle, const MuscleInputs& in,
                                       MuscleOutputs& out) {
    const MillardMuscleParameters& p = muscle.getParameters();
    const double l_o = p.optimal_fiber_length;
    const double l_s = p.tendon_slack_length;
    const double l_min = muscle.getMinimumFiberLength();
    const bool rigid = muscle.getFormulation() == MillardFormulation::RigidTendon;

    // A rigid tendon fixes the fiber by the path; an elastic one takes the fiber-length state.
    const double fiber_length_m =
        rigid
            ? std::max(muscle.getPennation().calcFiberLengthFromPath(in.path_length_m, l_s), l_min)
            : std::max(in.fiber_length_m, l_min);
    MillardPositionLevel pos;
    pos.geometry = calcFiberGeometry(muscle.getPennation(), fiber_length_m, in.path_length_m);
    const FiberGeometry& g = pos.geometry;
    pos.normalized_fiber_length = fiber_length_m / l_o;
    pos.normalized_tendon_length = g.tendon_length_m / l_s;
    pos.passive_force_length =
        muscle.getFiberForceLengthCurve().calcValueAndSlope(pos.normalized_fiber_length);
    pos.active_force_length =
        muscle.getActiveForceLengthCurve().calcValueAndSlope(pos.normalized_fiber_length);
    pos.activation = muscle.getActivationDynamics().clampActivation(in.activation);
    pos.tendon_force_multiplier = std::numeric_limits<double>::quiet_NaN();
    pos.tendon_stiffness_Npm = std::numeric_limits<double>::infinity();
    if (!rigid) {
        const CurveSlope tendon =
            muscle.getTendonForceLengthCurve().calcValueAndSlope(pos.normalized_tendon_length);
        pos.tendon_force_multiplier = tendon.value;
        pos.tendon_stiffness_Npm = tendon.first_derivative * p.max_isometric_force / l_s;
    }

    out.activation = pos.activation;
    out.fiber_length_m = fiber_length_m;
    out.normalized_fiber_length = pos.normalized_fiber_length;
    out.pennation_angle_rad = g.pennation_angle_rad;
    out.cos_pennation_angle = g.cos_pennation;
    out.fiber_length_along_tendon_m = fiber_length_m * g.cos_pennation;
    out.tendon_length_m = g.tendon_length_m;
    out.normalized_tendon_length = pos.normalized_tendon_length;
    out.tendon_strain = pos.normalized_tendon_length - 1.0;
    out.active_force_length_multiplier = pos.active_force_length.value;
    out.passive_force_multiplier = pos.passive_force_length.value;
    return pos;
}

FiberVelocitySolution solveRigidTendonFiberVelocity(const MillardMuscle& muscle,
                                                    const MillardPositionLevel& position,
                                                    double path_lengthening_speed_mps) {
    const MillardMuscleParameters& p = muscle.getParameters();
    const FiberGeometry& g = position.geometry;
    if (g.tendon_length_m < p.tendon_slack_length - kSignificantReal) {
        return {0.0, 1.0}; // a buckled tendon: the fiber is at rest
    }
    const double velocity_scale_mps = p.optimal_fiber_length * p.max_contraction_velocity;
    const double v_norm = path_lengthening_speed_mps * g.cos_pennation / velocity_scale_mps;
    return {v_norm, muscle.getForceVelocityCurve().calcValue(v_norm)};
}

FiberVelocitySolution solveUndampedFiberVelocity(const MillardMuscle& muscle,
                                                 const MillardPositionLevel& position) {
    const double cos_phi = position.geometry.cos_pennation;
    const double a = position.activation;
    const double f_l = position.active_force_length.value;
    if (!(cos_phi > kSignificantReal) || !(a > kSignificantReal) || !(f_l > kSignificantReal)) {
        throw MuscleSolveError(muscle.getName() +
                               ": the undamped fiber velocity is undefined (cos pennation " +
                               formatNumber(cos_phi) + ", activation " + formatNumber(a) +
                               ", active force-length " + formatNumber(f_l) + ")");
    }
    const double f_v =
        (position.tendon_force_multiplier / cos_phi - position.passive_force_length.value) /
        (a * f_l);
    return {muscle.getForceVelocityInverseCurve().calcValue(f_v), f_v};
}

FiberVelocitySolution solveDampedFiberVelocity(const MillardMuscle& muscle,
                                               const MillardPositionLevel& position) {
    // Newton on ṽ for R(ṽ) = F_o (ā f_L f_V(ṽ) + f_PE + β ṽ) cos φ − F_o f_SE = 0, seeded with the
    // undamped answer (floored so it is always defined), as OpenSim does.
    const MillardMuscleParameters& p = muscle.getParameters();
    const double F_o = p.max_isometric_force;
    const double beta = p.fiber_damping;
    const double cos_phi = position.geometry.cos_pennation;
    const double a = position.activation;
    const double f_l = position.active_force_length.value;
    const double f_pe = position.passive_force_length.value;
    const double f_se = position.tendon_force_multiplier;
    const ForceVelocityCurve& force_velocity = muscle.getForceVelocityCurve();

    const double tolerance_N = std::max(1e-10 * F_o, 100.0 * kSignificantReal);
    const double f_seed =
        (f_se / std::max(cos_phi, 0.01) - f_pe) / (std::max(a, 0.01) * std::max(f_l, 0.01));
    double v_norm = clamp(-1.0, muscle.getForceVelocityInverseCurve().calcValue(f_seed), 1.0);
    double f_v = 1.0;
    double residual_N = 1e10;
    for (int it = 0; it < kMaxVelocityIterations && std::abs(residual_N) > tolerance_N; ++it) {
        const CurveSlope fv = force_velocity.calcValueAndSlope(v_norm);
        f_v = fv.value;
        residual_N = F_o * (a * f_l * fv.value + f_pe + beta * v_norm) * cos_phi - F_o * f_se;
        const double slope_N = F_o * (a * f_l * fv.first_derivative + beta) * cos_phi;
        if (std::abs(residual_N) > tolerance_N) {
            // slope >= F_o β cos φ > 0 with β >= 0.001: never flat (OpenSim's random nudge for a
            // flat slope is unreachable and not reproduced).
            v_norm -= residual_N / slope_N;
        }
    }
    if (!(std::abs(residual_N) <= tolerance_N)) {
        // A non-finite residual (a non-finite state, e.g. a diverging trial stage) ends the loop
        // at once; say so rather than blame the iteration count.
        const std::string why = std::isfinite(residual_N) ? "did not converge in 20 iterations"
                                                          : "cannot start from this state";
        throw MuscleSolveError(muscle.getName() + ": fiber-velocity Newton " + why + " (residual " +
                               formatNumber(residual_N) + " N, activation " + formatNumber(a) +
                               ", fiber length " + formatNumber(position.geometry.fiber_length_m) +
                               " m)");
    }
    return {v_norm, f_v};
}

void applyVelocityLevel(const MillardMuscle& muscle, const MuscleInputs& in,
                        const MillardPositionLevel& position, FiberVelocitySolution velocity,
                        MuscleOutputs& out) {
    const MillardMuscleParameters& p = muscle.getParameters();
    const FiberGeometry& g = position.geometry;
    const double l = g.fiber_length_m;
    const bool rigid = muscle.getFormulation() == MillardFormulation::RigidTendon;
    double v_norm = velocity.normalized_fiber_velocity;
    double f_v = velocity.force_velocity_multiplier;
    const double velocity_scale_mps = p.optimal_fiber_length * p.max_contraction_velocity;
    double v_mps = v_norm * velocity_scale_mps;
    double phi_dot =
        muscle.getPennation().calcPennationAngularVelocity(l, v_mps, g.pennation_angle_rad);
    double v_at = v_mps * g.cos_pennation - l * g.sin_pennation * phi_dot;
    double v_t = rigid ? 0.0
                       : in.path_lengthening_speed_mps - v_mps * g.cos_pennation +
                             l * g.sin_pennation * phi_dot;
    // A fiber at its minimum length that would shorten further is held there (docs/PHYSICS.md
    // §5.3).
    const double l_min = muscle.getMinimumFiberLength();
    const bool clamped = (l <= l_min && v_mps <= 0.0) || l < l_min;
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
    out.normalized_tendon_velocity = v_t / p.tendon_slack_length;
    out.pennation_angular_velocity_radps = phi_dot;
    out.clamped = clamped;
    out.fiber_length_derivative_mps = rigid ? 0.0 : v_mps;
}

void calcForceLevel(const MillardMuscle& muscle, const MuscleInputs& in,
                    const MillardPositionLevel& position, MuscleOutputs& out) {
    const MillardMuscleParameters& p = muscle.getParameters();
    const double F_o = p.max_isometric_force;
    const double l_o = p.optimal_fiber_length;
    const FiberGeometry& g = position.geometry;
    const double l = g.fiber_length_m;
    const bool rigid = muscle.getFormulation() == MillardFormulation::RigidTendon;
    if (!(l > kSignificantReal) || !(g.cos_pennation > kSignificantReal)) {
        throw MuscleSolveError(muscle.getName() + ": fiber length " + formatNumber(l) +
                               " m or cos(pennation) " + formatNumber(g.cos_pennation) +
                               " is not positive");
    }
    double k_t = position.tendon_stiffness_Npm;
    if (out.clamped) {
        out.active_fiber_force_N = out.passive_fiber_elastic_force_N = 0.0;
        out.passive_fiber_damping_force_N = out.passive_fiber_force_N = 0.0;
        out.fiber_force_N = out.fiber_force_along_tendon_N = 0.0;
        out.fiber_stiffness_Npm = out.fiber_stiffness_along_tendon_Npm = 0.0;
        k_t = 0.0;
    } else {
        const double a = position.activation;
        const CurveSlope& f_l = position.active_force_length;
        const CurveSlope& f_pe = position.passive_force_length;
        const double f_v = out.force_velocity_multiplier;
        double f_act = F_o * (a * f_l.value * f_v);
        double f_pe_N = F_o * f_pe.value;
        double f_d = F_o * p.fiber_damping * out.normalized_fiber_velocity;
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
        const double dphi_dl = muscle.getPennation().calcPennationAngleLengthDerivative(l);
        const double k_m =
            F_o * (a * f_l.first_derivative / l_o * f_v + f_pe.first_derivative / l_o);
        const double dfmat_dl = k_m * g.cos_pennation - f_m * g.sin_pennation * dphi_dl;
        const double dlat_dl = g.cos_pennation - l * g.sin_pennation * dphi_dl;
        out.fiber_stiffness_Npm = k_m;
        out.fiber_stiffness_along_tendon_Npm = dfmat_dl / dlat_dl;
    }
    const double f_se = position.tendon_force_multiplier;
    out.tendon_stiffness_Npm = k_t;
    out.tendon_force_multiplier = rigid ? out.fiber_force_along_tendon_N / F_o : f_se;
    out.tendon_force_N = rigid ? out.fiber_force_along_tendon_N : F_o * f_se;
    out.equilibrium_residual_N = out.fiber_force_along_tendon_N - out.tendon_force_N;

    const double v_mps = out.fiber_velocity_mps;
    out.fiber_active_power_W =
        -(out.active_fiber_force_N + out.passive_fiber_damping_force_N) * v_mps;
    out.fiber_passive_power_W = -out.passive_fiber_elastic_force_N * v_mps;
    out.tendon_power_W = -out.tendon_force_N * out.tendon_velocity_mps;
    out.muscle_power_W = -in.path_lengthening_speed_mps * out.tendon_force_N;
    const double k_mat = out.fiber_stiffness_along_tendon_Npm;
    if (rigid) {
        out.muscle_stiffness_Npm = k_mat;
    } else {
        // Fiber and tendon in series; a zero or opposite pair gives no finite series stiffness.
        out.muscle_stiffness_Npm =
            std::abs(k_mat * k_t) > 0.0 && std::abs(k_mat + k_t) > kSignificantReal
                ? k_mat * k_t / (k_mat + k_t)
                : 0.0;
    }
}

} // namespace musclesim::detail
