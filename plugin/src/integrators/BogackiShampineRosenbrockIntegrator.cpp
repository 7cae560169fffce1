#include "musclesim/integrators/BogackiShampineRosenbrockIntegrator.h"

#include "musclesim/integrators/StepControl.h"

#include "musclesim/base/ParameterError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace musclesim {

using namespace SimTK;

namespace {

// ROS34PW2 (Rang & Angermann 2005). Stage i solves
//   (I − hγJ) k_i = h f(t + c_i h, y + Σ_j α_ij k_j) + h J Σ_j γ_ij k_j,
// then y_{n+1} = y + Σ b_i k_i with the error estimate Σ (b_i − b̂_i) k_i. The time-derivative
// term of the non-autonomous form is left out: for a W-method that is one more approximation of
// the Jacobian (of the autonomous system with t as a state), which the order conditions allow.
constexpr int kStages = 4;
constexpr double kGamma = 0.435866521508459;
constexpr double kAlpha[kStages][kStages - 1] = {{0.0, 0.0, 0.0},
                                                 {0.87173304301691801, 0.0, 0.0},
                                                 {0.84457060015369423, -0.11299064236484185, 0.0},
                                                 {0.0, 0.0, 1.0}};
constexpr double kGammaBelow[kStages][kStages - 1] = {
    {0.0, 0.0, 0.0},
    {-0.87173304301691801, 0.0, 0.0},
    {-0.90338057013044082, 0.054180672388095326, 0.0},
    {0.24212380706095346, -1.2232505839045147, 0.54526025533510214}};
constexpr double kC[kStages] = {0.0, 0.87173304301691801, 0.73157995778885238, 1.0};
constexpr double kB[kStages] = {0.24212380706095346, -1.2232505839045147, 1.5452602553351020,
                                0.435866521508459};
constexpr double kBHat[kStages] = {0.37810903145819369, -0.096042292212423178, 0.5,
                                   0.2179332607542295};
/// The embedded estimate is second order: the local error scales as h^3.
constexpr double kErrorExponent = 1.0 / 3.0;
/// Power iterations for the Jacobian's spectral radius.
constexpr int kPowerIterations = 30;

} // namespace

BogackiShampineRosenbrockIntegrator::BogackiShampineRosenbrockIntegrator(const System& system)
    : m_explicit(system), m_evaluator(system), m_report_evaluator(system) {}

void BogackiShampineRosenbrockIntegrator::setAccuracy(double accuracy) {
    m_explicit.setAccuracy(accuracy); // validates; both methods read it from there
}

void BogackiShampineRosenbrockIntegrator::setInitialStepSize(double step_s) {
    m_explicit.setInitialStepSize(step_s); // validates
    m_initial_step_s = step_s;
}

void BogackiShampineRosenbrockIntegrator::setMaximumStepSize(double step_s) {
    m_explicit.setMaximumStepSize(step_s); // validates
    m_max_step_s = step_s;
}

void BogackiShampineRosenbrockIntegrator::setPrescribedMotionIsSteady(bool steady) {
    m_explicit.setPrescribedMotionIsSteady(steady);
    m_evaluator.setPrescribedMotionIsSteady(steady);
    m_report_evaluator.setPrescribedMotionIsSteady(steady);
}

void BogackiShampineRosenbrockIntegrator::setExplicitDerivative(ExplicitDerivative* derivative) {
    m_explicit.setExplicitDerivative(derivative);
    m_evaluator.setExplicitDerivative(derivative);
    m_reports_by_derivative = derivative != nullptr;
}

void BogackiShampineRosenbrockIntegrator::setJacobianRefreshInterval(int steps) {
    requireParameter(steps >= 1, "integrator", "jacobian_refresh_interval", steps,
                     "an integer >= 1 (accepted W steps)");
    m_jacobian_refresh_steps = steps;
}

void BogackiShampineRosenbrockIntegrator::setFinalTime(double t_final_s) {
    requireParameter(!std::isnan(t_final_s), "integrator", "final_time", t_final_s,
                     "a time [s] or +infinity");
    m_final_time_s = t_final_s;
}

void BogackiShampineRosenbrockIntegrator::setReportStage(Stage stage) {
    if (stage < Stage::Time || stage > Stage::Acceleration) {
        throw InvalidParameterError("integrator: report_stage = " + stage.getName() +
                                    " is out of range; allowed: a stage from Time to "
                                    "Acceleration");
    }
    m_report_stage = stage;
}

void BogackiShampineRosenbrockIntegrator::initialize(const State& state) {
    m_explicit.setInitialStepSize(m_initial_step_s);
    m_explicit.initialize(state); // refuses what neither method handles
    m_report_state = &m_explicit.getState();
    m_in_w_phase = m_switch_back_pending = m_go_stiff_pending = false;
    m_policy.reset();
    m_explicit_steps_done = m_explicit_attempts_done = m_explicit_realizations_done = 0;
    m_w_steps = m_w_attempts = m_jacobians = m_switches = 0;
    const int n = m_explicit.getY().size();
    for (Vector* v :
         {&m_y, &m_f, &m_y_previous, &m_f_previous, &m_stage, &m_stage_f, &m_trial, &m_error,
          &m_interpolated, &m_k[0], &m_k[1], &m_k[2], &m_k[3], &m_probe_direction}) {
        v->resize(n);
    }
    m_probe_direction = 0.0;
    m_probed_radius_per_s = 0.0;
    m_jacobian.assign(static_cast<std::size_t>(n) * n, 0.0);
    m_lu.assign(static_cast<std::size_t>(n) * n, 0.0);
    m_work.assign(2 * static_cast<std::size_t>(n), 0.0);
    m_pivots.assign(n, 0);
    // The W-method's working states, made once: later phases only set their time and y.
    m_evaluator.reset(m_explicit.getState());
    m_report_evaluator.reset(m_explicit.getState());
    if (m_mode == Mode::RosenbrockOnly) {
        enterRosenbrockPhase();
        m_switches = 0;
    }
}

const State& BogackiShampineRosenbrockIntegrator::getState() const {
    return *m_report_state;
}

int BogackiShampineRosenbrockIntegrator::getNumStepsAttempted() const {
    return m_explicit_attempts_done + m_explicit.getNumStepsAttempted() + m_w_attempts;
}

int BogackiShampineRosenbrockIntegrator::getNumRealizations() const {
    return m_explicit_realizations_done + m_explicit.getNumRealizations() +
           m_evaluator.getNumRealizations() + m_report_evaluator.getNumRealizations();
}

bool BogackiShampineRosenbrockIntegrator::explicitStep(double t_stop_s) {
    m_report_state = &m_explicit.getState(); // also what a failure leaves behind
    const double t_stop = std::min(t_stop_s, m_final_time_s);
    m_explicit.step(t_stop);
    // A step cut short to end at a sample time says nothing about what limits the step size.
    if (m_mode != Mode::Switching || m_explicit.getTime() == t_stop) {
        return false;
    }
    if (m_policy.isProbeDue()) {
        probeSpectralRadius();
    }
    return m_policy.onExplicitStep(m_explicit.getLastStepSize(), m_probed_radius_per_s);
}

void BogackiShampineRosenbrockIntegrator::probeSpectralRadius() {
    // One step of the nonlinear power method (as RKC estimates its spectral radius): the
    // direction persists between probes, so successive probes converge on the dominant mode.
    const Vector& y = m_explicit.getY();
    const Vector& f = m_explicit.getYDot();
    const int n = y.size();
    double v_norm = std::sqrt(m_probe_direction.normSqr());
    if (!(v_norm > 0.0) || !std::isfinite(v_norm)) {
        m_probe_direction = 1.0;
        v_norm = std::sqrt(static_cast<double>(n));
    }
    const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
    const double epsilon = root_eps * std::max(1.0, std::sqrt(y.normSqr())) / v_norm;
    for (int i = 0; i < n; ++i) {
        m_stage[i] = y[i] + epsilon * m_probe_direction[i];
    }
    if (m_state_has_history) {
        m_evaluator.adoptState(m_explicit.getState()); // f(y + εv) with the same history as f(y)
    }
    if (!m_evaluator.evaluate(m_explicit.getTime(), m_stage, m_stage_f)) {
        return; // keep the last estimate
    }
    double w_norm2 = 0.0;
    for (int i = 0; i < n; ++i) {
        const double w = (m_stage_f[i] - f[i]) / epsilon;
        m_probe_direction[i] = w;
        w_norm2 += w * w;
    }
    m_probed_radius_per_s = std::sqrt(w_norm2) / v_norm;
}

void BogackiShampineRosenbrockIntegrator::enterRosenbrockPhase() {
    if (m_state_has_history) {
        m_evaluator.adoptState(m_explicit.getState()); // the history the explicit steps made
    }
    m_t_s = m_t_previous_s = m_explicit.getTime();
    m_y = m_explicit.getY();
    m_f = m_explicit.getYDot();
    m_y_previous = m_y;
    m_f_previous = m_f;
    m_h_s = m_explicit.getNextStepSize();
    m_in_w_phase = true;
    m_switch_back_pending = m_go_stiff_pending = false;
    m_policy.onEnterRosenbrock();
    ++m_switches;
    computeJacobian();
}

void BogackiShampineRosenbrockIntegrator::enterExplicitPhase() {
    m_explicit_steps_done += m_explicit.getNumStepsTaken();
    m_explicit_attempts_done += m_explicit.getNumStepsAttempted();
    m_explicit_realizations_done += m_explicit.getNumRealizations();
    m_evaluator.restore(m_t_s, m_y);
    m_explicit.setInitialStepSize(m_policy.onEnterExplicit(m_h_s, m_spectral_radius_per_s));
    m_explicit.initialize(m_evaluator.getState());
    m_report_state = &m_explicit.getState();
    m_in_w_phase = m_switch_back_pending = false;
    ++m_switches;
}

void BogackiShampineRosenbrockIntegrator::computeJacobian() {
    const int n = m_y.size();
    ++m_jacobians;
    m_steps_since_jacobian = 0;
    const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
    for (int c = 0; c < n; ++c) {
        const double y_c = m_y[c];
        // Relative to the error norm's scale max(1, |y_c|).
        const double delta = root_eps * std::max(1.0, std::abs(y_c));
        m_stage = m_y;
        m_stage[c] = y_c + delta;
        const bool ok = m_evaluator.evaluate(m_t_s, m_stage, m_stage_f);
        for (int r = 0; r < n; ++r) {
            // A column whose evaluation throws stays zero: still a W-method, only less stable.
            m_jacobian[static_cast<std::size_t>(r) * n + c] =
                ok ? (m_stage_f[r] - m_f[r]) / delta : 0.0;
        }
    }
    // Spectral radius by power iteration: the geometric mean growth of ‖J^k v‖ over the last
    // two thirds of the iterations (a complex dominant pair makes single ratios oscillate).
    double* v = m_work.data();
    double* w = m_work.data() + n;
    std::fill(v, v + n, 1.0 / std::sqrt(static_cast<double>(n)));
    double log_growth = 0.0;
    int counted = 0;
    for (int k = 0; k < kPowerIterations; ++k) {
        double norm2 = 0.0;
        for (int r = 0; r < n; ++r) {
            double sum = 0.0;
            for (int c = 0; c < n; ++c) {
                sum += m_jacobian[static_cast<std::size_t>(r) * n + c] * v[c];
            }
            w[r] = sum;
            norm2 += sum * sum;
        }
        const double norm = std::sqrt(norm2);
        if (!(norm > 0.0) || !std::isfinite(norm)) {
            break;
        }
        if (k >= kPowerIterations / 3) {
            log_growth += std::log(norm);
            ++counted;
        }
        for (int r = 0; r < n; ++r) {
            v[r] = w[r] / norm;
        }
    }
    m_spectral_radius_per_s = counted > 0 ? std::exp(log_growth / counted) : 0.0;
}

void BogackiShampineRosenbrockIntegrator::factorIterationMatrix(double h) {
    const int n = m_y.size();
    double* a = m_lu.data();
    for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) {
            const std::size_t i = static_cast<std::size_t>(r) * n + c;
            a[i] = (r == c ? 1.0 : 0.0) - h * kGamma * m_jacobian[i];
        }
    }
    for (int k = 0; k < n; ++k) {
        int pivot = k;
        for (int r = k + 1; r < n; ++r) {
            if (std::abs(a[static_cast<std::size_t>(r) * n + k]) >
                std::abs(a[static_cast<std::size_t>(pivot) * n + k])) {
                pivot = r;
            }
        }
        m_pivots[k] = pivot;
        if (pivot != k) {
            std::swap_ranges(a + static_cast<std::size_t>(k) * n,
                             a + static_cast<std::size_t>(k + 1) * n,
                             a + static_cast<std::size_t>(pivot) * n);
        }
        const double diagonal = a[static_cast<std::size_t>(k) * n + k];
        if (diagonal == 0.0) {
            continue; // singular (h γ an eigenvalue's reciprocal): the solve yields inf, rejected
        }
        for (int r = k + 1; r < n; ++r) {
            double& factor = a[static_cast<std::size_t>(r) * n + k];
            factor /= diagonal;
            for (int c = k + 1; c < n; ++c) {
                a[static_cast<std::size_t>(r) * n + c] -=
                    factor * a[static_cast<std::size_t>(k) * n + c];
            }
        }
    }
}

void BogackiShampineRosenbrockIntegrator::solveIterationMatrix(double* b) const {
    const int n = m_y.size();
    const double* a = m_lu.data();
    for (int k = 0; k < n; ++k) {
        std::swap(b[k], b[m_pivots[k]]);
        for (int r = k + 1; r < n; ++r) {
            b[r] -= a[static_cast<std::size_t>(r) * n + k] * b[k];
        }
    }
    for (int k = n - 1; k >= 0; --k) {
        for (int c = k + 1; c < n; ++c) {
            b[k] -= a[static_cast<std::size_t>(k) * n + c] * b[c];
        }
        b[k] /= a[static_cast<std::size_t>(k) * n + k];
    }
}

void BogackiShampineRosenbrockIntegrator::rosenbrockStep() {
    // Refreshed here rather than after the last accepted step, so the working state that
    // after_step() sees is that step's end, not a Jacobian column's perturbed point.
    if (m_steps_since_jacobian >= m_jacobian_refresh_steps) {
        computeJacobian();
    }
    for (;;) {
        const detail::ClippedStep step =
            detail::clipStep(m_t_s, std::min(m_h_s, m_max_step_s), m_final_time_s);
        if (!step.advances) {
            m_evaluator.restore(m_t_s, m_y);
            m_report_state = &m_evaluator.getState();
            detail::throwCannotAdvance("Rosenbrock-W", m_t_s, step.step_s);
        }
        ++m_w_attempts;
        const double norm = attemptRosenbrockStep(step.step_s);
        // The derivative at the new point (the next step's first stage and the interpolant's
        // end slope): a throw here rejects the step like any other stage.
        if (std::isfinite(norm) && norm <= m_explicit.getAccuracy() &&
            m_evaluator.evaluate(step.end_time_s, m_trial, m_stage_f)) {
            m_evaluator.commitAcceptedStep();
            acceptRosenbrockStep(step, norm);
            return;
        }
        m_h_s = step.step_s *
                detail::rejectedStepShrink(norm, m_explicit.getAccuracy(), kErrorExponent);
        if (m_steps_since_jacobian > 0) {
            computeJacobian(); // a lagged Jacobian may be why the step failed
        }
    }
}

double BogackiShampineRosenbrockIntegrator::attemptRosenbrockStep(double h) {
    const int n = m_y.size();
    double* combination = m_work.data(); // Σ_j γ_ij k_j
    factorIterationMatrix(h);
    for (int s = 0; s < kStages; ++s) {
        for (int i = 0; i < n; ++i) {
            double argument = m_y[i], sum = 0.0;
            for (int j = 0; j < s; ++j) {
                argument += kAlpha[s][j] * m_k[j][i];
                sum += kGammaBelow[s][j] * m_k[j][i];
            }
            m_stage[i] = argument;
            combination[i] = sum;
        }
        if (s == 0) {
            m_stage_f = m_f;
        } else if (!m_evaluator.evaluate(m_t_s + kC[s] * h, m_stage, m_stage_f)) {
            return std::numeric_limits<double>::infinity();
        }
        double* k = m_k[s].updContiguousScalarData();
        for (int r = 0; r < n; ++r) {
            double product = 0.0;
            for (int c = 0; c < n; ++c) {
                product += m_jacobian[static_cast<std::size_t>(r) * n + c] * combination[c];
            }
            k[r] = h * (m_stage_f[r] + product);
        }
        solveIterationMatrix(k);
    }
    for (int i = 0; i < n; ++i) {
        double solution = m_y[i], error = 0.0;
        for (int s = 0; s < kStages; ++s) {
            solution += kB[s] * m_k[s][i];
            error += (kB[s] - kBHat[s]) * m_k[s][i];
        }
        m_trial[i] = solution;
        m_error[i] = error;
    }
    return detail::scaledMaxNorm(m_error, m_trial);
}

void BogackiShampineRosenbrockIntegrator::acceptRosenbrockStep(const detail::ClippedStep& step,
                                                        double norm) {
    m_t_previous_s = m_t_s;
    m_y_previous = m_y;
    m_f_previous = m_f;
    m_t_s = step.end_time_s;
    m_y = m_evaluator.getState().getY(); // prescribed motion may have adjusted y
    m_f = m_stage_f;
    ++m_w_steps;
    const double growth =
        detail::acceptedStepGrowth(norm, m_explicit.getAccuracy(), kErrorExponent);
    if (!step.clipped && growth >= detail::kMinStepGrowth) {
        m_h_s = step.step_s * growth;
    }
    ++m_steps_since_jacobian; // refreshed at the next step's start (see there)
    if (m_mode == Mode::Switching) {
        m_switch_back_pending = m_policy.onRosenbrockStep(
            step.step_s, m_y.size(), m_jacobian_refresh_steps, m_spectral_radius_per_s);
    }
}

const State& BogackiShampineRosenbrockIntegrator::interpolateTo(double t_s) {
    const double h = m_t_s - m_t_previous_s;
    const double theta = h > 0.0 ? (t_s - m_t_previous_s) / h : 1.0;
    // Cubic Hermite basis on [0, 1].
    const double one_minus = 1.0 - theta;
    const double h00 = (1.0 + 2.0 * theta) * one_minus * one_minus;
    const double h10 = theta * one_minus * one_minus;
    const double h01 = theta * theta * (3.0 - 2.0 * theta);
    const double h11 = theta * theta * (theta - 1.0);
    const int n = m_y.size();
    for (int i = 0; i < n; ++i) {
        m_interpolated[i] =
            h00 * m_y_previous[i] + h10 * h * m_f_previous[i] + h01 * m_y[i] + h11 * h * m_f[i];
    }
    if (m_state_has_history) {
        m_report_evaluator.adoptState(m_evaluator.getState()); // the history at the step's end
    }
    if (m_reports_by_derivative) {
        // Its reader computes by plain code from t and y (ExplicitDerivative.h): nothing to
        // realize, and nothing that can fail here.
        m_report_evaluator.setReportPoint(t_s, m_interpolated);
    } else if (!m_report_evaluator.realizeThrough(t_s, m_interpolated, m_report_stage)) {
        m_evaluator.restore(m_t_s, m_y);
        m_report_state = &m_evaluator.getState();
        throw std::runtime_error(
            "the model could not be evaluated at the interpolated sample t = " + formatNumber(t_s) +
            " s");
    }
    m_report_state = &m_report_evaluator.getState();
    return *m_report_state;
}

} // namespace musclesim
