// The Millard muscle's initial equilibrium (docs/PHYSICS.md §7): OpenSim's damped Newton, and
// musclesim's bracketing fallback where OpenSim would give up.

#include "MillardSolution.h"
#include "musclesim/base/NumberText.h"
#include "musclesim/base/NumericConstants.h"
#include "musclesim/physics/MillardMuscle.h"

#include <algorithm>
#include <cmath>

namespace musclesim {

namespace {

/// Outer iterations allowed for the Newton solve (OpenSim's limit).
constexpr int kMaxNewtonIterations = 200;
/// Bisections allowed for the fallback: far more than the ~52 that halve any bracket to rounding.
constexpr int kMaxBisections = 200;

double sign(double x) {
    return (x > 0.0) - (x < 0.0);
}

/// The static residual E(l) = F_o (ā f_L + f_PE) cos φ − F_o f_SE (f_V = 1, no damping) at one
/// activation and path length, and its slope in l.
class StaticEquilibrium {
public:
    struct Evaluation {
        detail::FiberGeometry geometry;
        double fiber_force_N;
        double residual_N;
    };

    StaticEquilibrium(const MillardMuscle& muscle, double activation, double path_length_m)
        : m_muscle(muscle), m_p(muscle.getParameters()),
          m_activation(muscle.getActivationDynamics().clampActivation(activation)),
          m_path_length_m(path_length_m),
          m_tolerance_N(std::max(1e-8 * m_p.max_isometric_force, 10.0 * kSignificantReal)) {}

    double getActivation() const { return m_activation; }
    double getToleranceN() const { return m_tolerance_N; }
    double getMinimumFiberLength() const { return m_muscle.getMinimumFiberLength(); }
    /// The fiber length at which the tendon has this normalized length.
    double calcFiberLengthAtTendonLength(double normalized_tendon_length) const {
        return m_muscle.getPennation().calcFiberLengthFromPath(
            m_path_length_m, normalized_tendon_length * m_p.tendon_slack_length);
    }

    Evaluation evaluate(double fiber_length_m) const {
        const double F_o = m_p.max_isometric_force;
        Evaluation e;
        e.geometry =
            detail::calcFiberGeometry(m_muscle.getPennation(), fiber_length_m, m_path_length_m);
        const double l_norm = fiber_length_m / m_p.optimal_fiber_length;
        e.fiber_force_N =
            F_o * (m_activation * m_muscle.getActiveForceLengthCurve().calcValue(l_norm) +
                   m_muscle.getFiberForceLengthCurve().calcValue(l_norm));
        e.residual_N = e.fiber_force_N * e.geometry.cos_pennation - calcTendonForceN(e);
        return e;
    }

    double calcTendonForceN(const Evaluation& e) const {
        return m_p.max_isometric_force * m_muscle.getTendonForceLengthCurve().calcValue(
                                             e.geometry.tendon_length_m / m_p.tendon_slack_length);
    }

    /// dE/dl from the fiber and tendon stiffnesses along the tendon.
    double calcSlopeNpm(const Evaluation& e) const {
        const double F_o = m_p.max_isometric_force;
        const double l_o = m_p.optimal_fiber_length;
        const double l_s = m_p.tendon_slack_length;
        const detail::FiberGeometry& g = e.geometry;
        const double l = g.fiber_length_m;
        const double l_norm = l / l_o;
        const double dphi_dl = m_muscle.getPennation().calcPennationAngleLengthDerivative(l);
        const double k_m =
            F_o *
            (m_activation * m_muscle.getActiveForceLengthCurve().calcDerivative(l_norm, 1) +
             m_muscle.getFiberForceLengthCurve().calcDerivative(l_norm, 1)) /
            l_o;
        const double dfmat = k_m * g.cos_pennation - e.fiber_force_N * g.sin_pennation * dphi_dl;
        const double dft =
            m_muscle.getTendonForceLengthCurve().calcDerivative(g.tendon_length_m / l_s, 1) * F_o /
            l_s * (l * g.sin_pennation * dphi_dl - g.cos_pennation);
        return dfmat - dft;
    }

private:
    const MillardMuscle& m_muscle;
    const MillardMuscleParameters& m_p;
    double m_activation;
    double m_path_length_m;
    double m_tolerance_N;
};

struct NewtonOutcome {
    StaticEquilibrium::Evaluation last;
    int iterations;
};

/// OpenSim's solve: Newton from the fiber length that stretches the tendon by 1%, each step
/// backtracked (h = 1, 1/2, ..., 2^-26) until the residual shrinks, the fiber kept above l_min.
NewtonOutcome solveByNewton(const StaticEquilibrium& equilibrium) {
    const double l_min = equilibrium.getMinimumFiberLength();
    const double tolerance_N = equilibrium.getToleranceN();
    double l = std::max(equilibrium.calcFiberLengthAtTendonLength(1.01), l_min);
    StaticEquilibrium::Evaluation e = equilibrium.evaluate(l);
    double slope = equilibrium.calcSlopeNpm(e);
    double previous_residual = e.residual_N;
    double previous_l = l;
    int it = 0;
    while (std::abs(e.residual_N) > tolerance_N && it < kMaxNewtonIterations) {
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
            e = equilibrium.evaluate(l);
            if (h <= kSqrtEpsilon) {
                break;
            }
            h *= 0.5;
        } while (std::abs(e.residual_N) >= std::abs(previous_residual));
        previous_residual = e.residual_N;
        previous_l = l;
        slope = equilibrium.calcSlopeNpm(e);
        ++it;
    }
    return {e, it};
}

/// musclesim's fallback where OpenSim throws MuscleCannotEquilibrate: at the fiber length that
/// leaves the tendon just slack, E >= 0 (no tendon force); at l_min E <= 0 unless the fiber
/// out-pulls the tendon even there, in which case the fiber rests at its minimum length.
/// Bisection on that bracket always ends. `iterations` counts on from Newton's.
EquilibriumResult solveByBracketing(const StaticEquilibrium& equilibrium, const std::string& name,
                                    int iterations) {
    const double l_min = equilibrium.getMinimumFiberLength();
    const double tolerance_N = equilibrium.getToleranceN();
    const double l_slack = equilibrium.calcFiberLengthAtTendonLength(1.0);
    const StaticEquilibrium::Evaluation at_min = equilibrium.evaluate(l_min);
    if (!(l_slack > l_min) || at_min.residual_N >= 0.0) {
        return {EquilibriumResult::Status::FiberAtMinimumLength,
                l_min,
                equilibrium.calcTendonForceN(at_min),
                at_min.residual_N,
                iterations,
                true};
    }
    double lo = l_min, hi = l_slack;
    StaticEquilibrium::Evaluation mid = at_min;
    for (int k = 0; k < kMaxBisections && hi - lo > kEpsilon * hi; ++k, ++iterations) {
        mid = equilibrium.evaluate(0.5 * (lo + hi));
        if (std::abs(mid.residual_N) < tolerance_N) {
            break;
        }
        (mid.residual_N < 0.0 ? lo : hi) = mid.geometry.fiber_length_m;
    }
    // The bracket narrowed to rounding without the residual vanishing: a jump, not a root.
    if (!(std::abs(mid.residual_N) < tolerance_N)) {
        throw MuscleCannotEquilibrateError(
            name + ": the initial equilibrium has no root between the minimum fiber length " +
            formatNumber(l_min) + " m and the slack-tendon length " + formatNumber(l_slack) +
            " m (residual " + formatNumber(mid.residual_N) + " N at fiber length " +
            formatNumber(mid.geometry.fiber_length_m) + " m, activation " +
            formatNumber(equilibrium.getActivation()) + ")");
    }
    return {EquilibriumResult::Status::Converged,
            mid.geometry.fiber_length_m,
            equilibrium.calcTendonForceN(mid),
            mid.residual_N,
            iterations,
            true};
}

} // namespace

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
    const StaticEquilibrium equilibrium(*this, activation, path_length_m);
    const NewtonOutcome newton = solveByNewton(equilibrium);
    const StaticEquilibrium::Evaluation& e = newton.last;
    if (std::abs(e.residual_N) < equilibrium.getToleranceN()) {
        return {EquilibriumResult::Status::Converged,
                std::max(e.geometry.fiber_length_m, m_minimum_fiber_length_m),
                equilibrium.calcTendonForceN(e),
                e.residual_N,
                newton.iterations,
                false};
    }
    if (e.geometry.fiber_length_m <= m_minimum_fiber_length_m) {
        const StaticEquilibrium::Evaluation at_bound =
            equilibrium.evaluate(m_minimum_fiber_length_m);
        return {EquilibriumResult::Status::FiberAtMinimumLength,
                m_minimum_fiber_length_m,
                equilibrium.calcTendonForceN(at_bound),
                at_bound.residual_N,
                newton.iterations,
                false};
    }
    return solveByBracketing(equilibrium, m_name, newton.iterations);
}

} // namespace musclesim
