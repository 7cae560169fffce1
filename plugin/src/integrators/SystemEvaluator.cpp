#include "musclesim/integrators/SystemEvaluator.h"

#include "musclesim/base/ParameterError.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace musclesim::detail {

using namespace SimTK;

void SystemEvaluator::reset(const State& state) {
    // With an explicit derivative the State has no history, so a working state of the same
    // system need only take the time and y: a State copy costs ~400,000 instructions (its
    // caches), some 80 plain-code evaluations.
    const bool same_system =
        m_derivative && m_state.getSystemStage() >= Stage::Model &&
        m_state.getSystemTopologyStageVersion() == state.getSystemTopologyStageVersion() &&
        m_state.getNY() == state.getNY();
    if (same_system) {
        restore(state.getTime(), state.getY());
    } else {
        m_state = state;
    }
    m_state_is_behind = false;
    m_next_y.resize(state.getNY());
    m_system.prescribe(m_state);
    m_system.realize(m_state, Stage::Acceleration);
    m_realizations = 1;
}

bool SystemEvaluator::evaluate(double t_s, const Vector& y, Vector& ydot) {
    if (m_derivative) {
        ++m_realizations;
        m_next_t_s = t_s;
        std::copy_n(y.getContiguousScalarData(), y.size(), m_next_y.updContiguousScalarData());
        m_state_is_behind = true;
        return m_derivative->evaluate(t_s, y.getContiguousScalarData(),
                                      ydot.updContiguousScalarData());
    }
    if (!realizeThrough(t_s, y, Stage::Acceleration)) {
        return false;
    }
    std::copy_n(m_state.getYDot().getContiguousScalarData(), ydot.size(),
                ydot.updContiguousScalarData());
    return true;
}

bool SystemEvaluator::realizeThrough(double t_s, const Vector& y, Stage stage) {
    ++m_realizations;
    m_state_is_behind = false;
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
    m_state_is_behind = false;
    m_state.updTime() = t_s;
    std::copy_n(y.getContiguousScalarData(), y.size(), m_state.updY().updContiguousScalarData());
}

void SystemEvaluator::catchUp() const {
    m_state_is_behind = false;
    m_state.updTime() = m_next_t_s;
    std::copy_n(m_next_y.getContiguousScalarData(), m_next_y.size(),
                m_state.updY().updContiguousScalarData());
}

} // namespace musclesim::detail
