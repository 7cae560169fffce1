#include "musclesim/integrators/SystemEvaluator.h"

#include "musclesim/physics/ParameterError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace musclesim::detail {

using namespace SimTK;

void SystemEvaluator::reset(const State& state) {
    m_state = state;
    m_system.prescribe(m_state);
    m_system.realize(m_state, Stage::Acceleration);
    m_realizations = 1;
}

bool SystemEvaluator::evaluate(double t_s, const Vector& y, Vector& ydot) {
    if (!realizeThrough(t_s, y, Stage::Acceleration)) {
        return false;
    }
    std::copy_n(m_state.getYDot().getContiguousScalarData(), ydot.size(),
                ydot.updContiguousScalarData());
    return true;
}

bool SystemEvaluator::realizeThrough(double t_s, const Vector& y, Stage stage) {
    ++m_realizations;
    try {
        m_state.updTime() = t_s;
        std::copy_n(y.getContiguousScalarData(), y.size(),
                    m_state.updY().updContiguousScalarData());
        if (!m_prescribed_motion_is_steady) {
            m_system.prescribe(m_state);
        }
        m_system.realize(m_state, stage);
        return true;
    } catch (const std::exception&) {
        return false; // Simbody's semantics: a failed trial evaluation rejects the step
    }
}

void SystemEvaluator::restore(double t_s, const Vector& y) {
    m_state.updTime() = t_s;
    std::copy_n(y.getContiguousScalarData(), y.size(), m_state.updY().updContiguousScalarData());
}

} // namespace musclesim::detail
