#include "musclesim/integrators/SystemEvaluator.h"

#include "musclesim/physics/ParameterError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace musclesim::detail {

using namespace SimTK;

namespace {

// Simbody's step-size controller (MODEL_SPEC §12).
constexpr double kSafety = 0.9;
constexpr double kMaxGrowth = 5.0;
constexpr double kMaxShrink = 0.1;
constexpr double kMinShrink = 0.9;

} // namespace

void SystemEvaluator::reset(const State& state) {
    m_state = state;
    m_system.prescribe(m_state);
    m_system.realize(m_state, Stage::Acceleration);
    m_realizations = 1;
}

bool SystemEvaluator::evaluate(double t_s, const Vector& y, Vector& ydot) {
    ++m_realizations;
    try {
        m_state.updTime() = t_s;
        std::copy_n(y.getContiguousScalarData(), y.size(),
                    m_state.updY().updContiguousScalarData());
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

void SystemEvaluator::restore(double t_s, const Vector& y) {
    m_state.updTime() = t_s;
    std::copy_n(y.getContiguousScalarData(), y.size(), m_state.updY().updContiguousScalarData());
}

double scaledMaxNorm(const Vector& error, const Vector& y) {
    const int n = error.size();
    const Real* e = error.getContiguousScalarData();
    const Real* yy = y.getContiguousScalarData();
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
        worst = std::max(worst, std::abs(e[i]) / std::max(1.0, std::abs(yy[i])));
    }
    return worst;
}

double acceptedStepGrowth(double norm, double accuracy, double exponent) {
    return norm > 0.0 ? std::min(kMaxGrowth, kSafety * std::pow(accuracy / norm, exponent))
                      : kMaxGrowth;
}

double rejectedStepShrink(double norm, double accuracy, double exponent) {
    return std::isfinite(norm)
               ? std::clamp(kSafety * std::pow(accuracy / norm, exponent), kMaxShrink, kMinShrink)
               : kMaxShrink;
}

void throwCannotAdvance(const char* integrator, double t_s, double step_s) {
    throw std::runtime_error(std::string("the ") + integrator +
                             " integrator cannot advance time at t = " + formatNumber(t_s) +
                             " s: the step size shrank to " + formatNumber(step_s) + " s");
}

} // namespace musclesim::detail
