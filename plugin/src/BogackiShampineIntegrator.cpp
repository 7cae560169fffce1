#include "musclesim/BogackiShampineIntegrator.h"

#include "musclesim/physics/ParameterError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace musclesim {

using namespace SimTK;

namespace {

// Simbody's step-size controller (MODEL_SPEC §12).
constexpr double kSafety = 0.9;
constexpr double kMaxGrowth = 5.0;
constexpr double kMinGrowth = 1.2; // below this the step is kept, avoiding needless changes
constexpr double kMaxShrink = 0.1;
constexpr double kMinShrink = 0.9;
/// The embedded estimate is second order: the local error scales as h^3.
constexpr double kErrorExponent = 1.0 / 3.0;
/// A step this close (relative to its size) to the stop time is stretched onto it rather than
/// leaving a sliver step behind.
constexpr double kStretch = 1e-3;

} // namespace

BogackiShampineIntegrator::BogackiShampineIntegrator(const System& system) : m_system(system) {}

void BogackiShampineIntegrator::setAccuracy(double accuracy) {
    requireParameter(accuracy > 0.0 && accuracy < 1.0, "integrator", "accuracy", accuracy,
                     "0 < accuracy < 1");
    m_accuracy = accuracy;
}

void BogackiShampineIntegrator::setInitialStepSize(double step_s) {
    requireParameter(step_s > 0.0 && std::isfinite(step_s), "integrator", "initial_step_size",
                     step_s, "initial_step_size > 0 s");
    m_next_step_s = step_s;
}

void BogackiShampineIntegrator::initialize(const State& state) {
    m_state = state;
    m_system.realize(m_state, Stage::Instance); // the counts below are known from Instance on
    if (m_state.getNQErr() + m_state.getNUErr() + m_state.getNUDotErr() > 0) {
        throw std::invalid_argument(
            "the Bogacki-Shampine integrator handles systems without constraints or quaternions "
            "only (this one has constraint errors nQErr = " +
            std::to_string(m_state.getNQErr()) + ", nUErr = " + std::to_string(m_state.getNUErr()) +
            ", nUDotErr = " + std::to_string(m_state.getNUDotErr()) +
            "); choose one of Simbody's integrators");
    }
    if (m_state.getNEventTriggers() > 0) {
        throw std::invalid_argument(
            "the Bogacki-Shampine integrator does not handle events (this system has " +
            std::to_string(m_state.getNEventTriggers()) +
            " event triggers); choose one of Simbody's integrators");
    }
    m_system.prescribe(m_state);
    m_system.realize(m_state, Stage::Acceleration);
    m_y = m_state.getY();
    m_k1 = m_state.getYDot();
    const int n = m_y.size();
    for (Vector* v : {&m_k2, &m_k3, &m_k4, &m_stage, &m_trial, &m_error}) {
        v->resize(n);
    }
    m_steps_taken = m_steps_attempted = 0;
    m_realizations = 1;
}

bool BogackiShampineIntegrator::evaluate(double t_s, const Vector& y, Vector& ydot) {
    ++m_realizations;
    try {
        m_state.updTime() = t_s;
        Real* state_y = m_state.updY().updContiguousScalarData();
        std::copy_n(y.getContiguousScalarData(), y.size(), state_y);
        if (!m_prescribed_motion_is_steady) {
            m_system.prescribe(m_state);
        }
        m_system.realize(m_state, Stage::Acceleration);
        std::copy_n(m_state.getYDot().getContiguousScalarData(), ydot.size(),
                    ydot.updContiguousScalarData());
        return true;
    } catch (const std::exception&) {
        return false; // Simbody's semantics: a failed trial evaluation rejects the step
    }
}

double BogackiShampineIntegrator::errorNorm(const Vector& error, const Vector& y) const {
    const int n = error.size();
    if (n == 0) {
        return 0.0;
    }
    const Real* e = error.getContiguousScalarData();
    const Real* yy = y.getContiguousScalarData();
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        const double scaled = e[i] / std::max(1.0, std::abs(yy[i]));
        sum = std::max(sum, std::abs(scaled));
    }
    return sum;
}

double BogackiShampineIntegrator::step(double t_stop_s) {
    const double t = m_state.getTime();
    const int n = m_y.size();
    const Real* y = m_y.getContiguousScalarData();
    const Real* k1 = m_k1.getContiguousScalarData();
    const Real* k2 = m_k2.getContiguousScalarData();
    const Real* k3 = m_k3.getContiguousScalarData();
    const Real* k4 = m_k4.getContiguousScalarData();
    Real* stage = m_stage.updContiguousScalarData();
    Real* trial = m_trial.updContiguousScalarData();
    Real* error = m_error.updContiguousScalarData();

    for (;;) {
        double h = m_next_step_s;
        const bool clipped = t + h * (1.0 + kStretch) >= t_stop_s;
        if (clipped) {
            h = t_stop_s - t;
        }
        if (!(t + h > t)) {
            // Leave the last accepted state behind for the caller's report.
            m_state.updTime() = t;
            std::copy_n(y, n, m_state.updY().updContiguousScalarData());
            throw std::runtime_error(
                "the Bogacki-Shampine integrator cannot advance time at t = " + formatNumber(t) +
                " s: the step size shrank to " + formatNumber(h) + " s");
        }
        ++m_steps_attempted;
        // Bogacki & Shampine (1989): c = (0, 1/2, 3/4, 1); the third-order solution is the
        // fourth stage's argument, so k4 is the next step's k1 (first same as last).
        for (int i = 0; i < n; ++i) {
            stage[i] = y[i] + 0.5 * h * k1[i];
        }
        bool ok = evaluate(t + 0.5 * h, m_stage, m_k2);
        if (ok) {
            for (int i = 0; i < n; ++i) {
                stage[i] = y[i] + 0.75 * h * k2[i];
            }
            ok = evaluate(t + 0.75 * h, m_stage, m_k3);
        }
        if (ok) {
            for (int i = 0; i < n; ++i) {
                trial[i] = y[i] + h * (2.0 / 9.0 * k1[i] + 1.0 / 3.0 * k2[i] + 4.0 / 9.0 * k3[i]);
            }
            ok = evaluate(t + h, m_trial, m_k4);
        }
        double norm = std::numeric_limits<double>::infinity();
        if (ok) {
            for (int i = 0; i < n; ++i) {
                error[i] = h * (-5.0 / 72.0 * k1[i] + 1.0 / 12.0 * k2[i] + 1.0 / 9.0 * k3[i] -
                                1.0 / 8.0 * k4[i]);
            }
            norm = errorNorm(m_error, m_trial);
        }
        if (std::isfinite(norm) && norm <= m_accuracy) {
            ++m_steps_taken;
            // The working state holds the trial solution realized to Acceleration; prescribed
            // motion may have adjusted its y, so take y from it.
            std::copy_n(m_state.getY().getContiguousScalarData(), n, m_y.updContiguousScalarData());
            std::copy_n(k4, n, m_k1.updContiguousScalarData());
            const double growth =
                norm > 0.0
                    ? std::min(kMaxGrowth, kSafety * std::pow(m_accuracy / norm, kErrorExponent))
                    : kMaxGrowth;
            if (!clipped && growth >= kMinGrowth) {
                m_next_step_s = h * growth;
            }
            return m_state.getTime();
        }
        const double shrink =
            std::isfinite(norm) ? std::clamp(kSafety * std::pow(m_accuracy / norm, kErrorExponent),
                                             kMaxShrink, kMinShrink)
                                : kMaxShrink;
        m_next_step_s = h * shrink;
    }
}

} // namespace musclesim
