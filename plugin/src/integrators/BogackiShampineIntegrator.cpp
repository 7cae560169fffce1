#include "musclesim/integrators/BogackiShampineIntegrator.h"

#include "musclesim/base/ParameterError.h"
#include "musclesim/integrators/StepControl.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace musclesim {

using namespace SimTK;

namespace {

/// The embedded estimate is second order: the local error scales as h^3.
constexpr double kErrorExponent = 1.0 / 3.0;

} // namespace

BogackiShampineIntegrator::BogackiShampineIntegrator(const System& system) : m_evaluator(system) {}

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

void BogackiShampineIntegrator::setMaximumStepSize(double step_s) {
    requireParameter(step_s > 0.0, "integrator", "maximum_step_size", step_s,
                     "maximum_step_size > 0 s");
    m_max_step_s = step_s;
}

void BogackiShampineIntegrator::initialize(const State& state) {
    m_evaluator.reset(state);
    const State& s = m_evaluator.getState();
    if (s.getNQErr() + s.getNUErr() + s.getNUDotErr() > 0) {
        throw std::invalid_argument(
            "the Bogacki-Shampine integrator handles systems without constraints or quaternions "
            "only (this one has constraint errors nQErr = " +
            std::to_string(s.getNQErr()) + ", nUErr = " + std::to_string(s.getNUErr()) +
            ", nUDotErr = " + std::to_string(s.getNUDotErr()) +
            "); choose one of Simbody's integrators");
    }
    if (s.getNEventTriggers() > 0) {
        throw std::invalid_argument(
            "the Bogacki-Shampine integrator does not handle events (this system has " +
            std::to_string(s.getNEventTriggers()) +
            " event triggers); choose one of Simbody's integrators");
    }
    m_y = s.getY();
    m_k1 = s.getYDot();
    const int n = m_y.size();
    for (Vector* v : {&m_k2, &m_k3, &m_k4, &m_stage, &m_trial, &m_error}) {
        v->resize(n);
    }
    m_steps_taken = m_steps_attempted = 0;
    m_last_step_s = 0.0;
}

double BogackiShampineIntegrator::step(double t_stop_s) {
    const double t = getTime();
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
        const detail::ClippedStep clipped_step =
            detail::clipStep(t, std::min(m_next_step_s, m_max_step_s), t_stop_s);
        const double h = clipped_step.step_s;
        if (!clipped_step.advances) {
            m_evaluator.restore(t, m_y); // the last accepted state, for the caller's report
            detail::throwCannotAdvance("Bogacki-Shampine", t, h);
        }
        ++m_steps_attempted;
        // Bogacki & Shampine (1989): c = (0, 1/2, 3/4, 1); the third-order solution is the
        // fourth stage's argument, so k4 is the next step's k1 (first same as last).
        for (int i = 0; i < n; ++i) {
            stage[i] = y[i] + 0.5 * h * k1[i];
        }
        bool ok = m_evaluator.evaluate(t + 0.5 * h, m_stage, m_k2);
        if (ok) {
            for (int i = 0; i < n; ++i) {
                stage[i] = y[i] + 0.75 * h * k2[i];
            }
            ok = m_evaluator.evaluate(t + 0.75 * h, m_stage, m_k3);
        }
        if (ok) {
            for (int i = 0; i < n; ++i) {
                trial[i] = y[i] + h * (2.0 / 9.0 * k1[i] + 1.0 / 3.0 * k2[i] + 4.0 / 9.0 * k3[i]);
            }
            ok = m_evaluator.evaluate(clipped_step.end_time_s, m_trial, m_k4);
        }
        double norm = std::numeric_limits<double>::infinity();
        if (ok) {
            for (int i = 0; i < n; ++i) {
                error[i] = h * (-5.0 / 72.0 * k1[i] + 1.0 / 12.0 * k2[i] + 1.0 / 9.0 * k3[i] -
                                1.0 / 8.0 * k4[i]);
            }
            norm = detail::scaledMaxNorm(m_error, m_trial);
        }
        if (std::isfinite(norm) && norm <= m_accuracy) {
            ++m_steps_taken;
            m_last_step_s = h;
            // The working state holds the trial solution realized to Acceleration; prescribed
            // motion may have adjusted its y, so take y from it.
            std::copy_n(getState().getY().getContiguousScalarData(), n,
                        m_y.updContiguousScalarData());
            std::copy_n(k4, n, m_k1.updContiguousScalarData());
            m_evaluator.commitAcceptedStep();
            const double growth = detail::acceptedStepGrowth(norm, m_accuracy, kErrorExponent);
            if (!clipped_step.clipped && growth >= detail::kMinStepGrowth) {
                m_next_step_s = h * growth;
            }
            return getTime();
        }
        m_next_step_s = h * detail::rejectedStepShrink(norm, m_accuracy, kErrorExponent);
    }
}

} // namespace musclesim
