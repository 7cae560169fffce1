#include "musclesim/physics/functions/ControlLinear.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/functions/FunctionData.h"

#include <algorithm>
#include <cmath>

namespace musclesim {

ControlLinear::ControlLinear(std::vector<double> t, std::vector<double> value, Options options)
    : m_t(std::move(t)), m_v(std::move(value)), m_options(options) {
    detail::validateFunctionData("ControlLinear", m_t, m_v, 1, "a control needs a node");
}

long ControlLinear::findNode(double t) const {
    return static_cast<long>(std::upper_bound(m_t.begin(), m_t.end(), t) - m_t.begin()) - 1;
}

double ControlLinear::calcLine(std::size_t k, double t) const {
    return m_v[k] + ((m_v[k + 1] - m_v[k]) / (m_t[k + 1] - m_t[k])) * (t - m_t[k]);
}

double ControlLinear::calcValue(double t) const {
    const long n = static_cast<long>(m_t.size());
    if (n == 1) {
        return m_v[0];
    }
    const bool extrapolate = !m_options.use_steps && m_options.extrapolate;
    const long i = findNode(t);
    if (i < 0) {
        return extrapolate ? calcLine(0, t) : m_v[0];
    }
    if (i >= n - 1) {
        return extrapolate ? calcLine(static_cast<std::size_t>(n - 2), t) : m_v[n - 1];
    }
    if (m_options.use_steps) {
        return t == m_t[i] ? m_v[i] : m_v[i + 1];
    }
    return calcLine(static_cast<std::size_t>(i), t);
}

double ControlLinear::calcDerivative(double t) const {
    const long n = static_cast<long>(m_t.size());
    if (n == 1 || m_options.use_steps) {
        return 0.0;
    }
    const long i = std::min(std::max(findNode(t), 0L), n - 2);
    const bool outside = t < m_t[0] || t >= m_t[n - 1];
    if (outside && !m_options.extrapolate) {
        return 0.0;
    }
    return (m_v[i + 1] - m_v[i]) / (m_t[i + 1] - m_t[i]);
}

std::vector<double> ControlLinear::getDiscontinuityTimes() const {
    if (!m_options.use_steps) {
        return {};
    }
    return m_t; // the value changes just after each node
}

std::string ControlLinear::describe() const {
    return std::string(m_options.use_steps ? "stepped" : "linear") + " control through " +
           std::to_string(m_t.size()) + " nodes over [" + formatNumber(m_t.front()) + ", " +
           formatNumber(m_t.back()) + "] s";
}

} // namespace musclesim
