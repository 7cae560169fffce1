#include "musclesim/physics/functions/PiecewiseFunctions.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/physics/functions/FunctionData.h"

#include <algorithm>
#include <cmath>

namespace musclesim {

namespace {

std::string describePoints(const char* what, const std::vector<double>& x,
                           const std::vector<double>& y) {
    return std::string(what) + " through " + std::to_string(x.size()) + " points over [" +
           formatNumber(x.front()) + ", " + formatNumber(x.back()) + "] s (u from " +
           formatNumber(y.front()) + " to " + formatNumber(y.back()) + ")";
}

} // namespace

PiecewiseConstantFunction::PiecewiseConstantFunction(std::vector<double> x, std::vector<double> y)
    : m_x(std::move(x)), m_y(std::move(y)) {
    detail::validateFunctionData("PiecewiseConstantFunction", m_x, m_y, 2, "OpenSim's minimum");
}

double PiecewiseConstantFunction::calcValue(double t) const {
    const std::size_t n = m_x.size();
    if (t < m_x[0] || std::abs(t - m_x[0]) <= kOpenSimRoundoff) {
        return m_y[0];
    }
    if (t > m_x[n - 1] || std::abs(t - m_x[n - 1]) <= kOpenSimRoundoff) {
        return m_y[n - 1];
    }
    return m_y[detail::findOpenSimInterval(m_x, t)];
}

std::vector<double> PiecewiseConstantFunction::getDiscontinuityTimes() const {
    // The value changes at x_1 ... x_{n-1} (it is y_0 up to x_0 and from x_0 to x_1 alike).
    return std::vector<double>(m_x.begin() + 1, m_x.end());
}

std::string PiecewiseConstantFunction::describe() const {
    return describePoints("piecewise constant", m_x, m_y);
}

PiecewiseLinearFunction::PiecewiseLinearFunction(std::vector<double> x, std::vector<double> y)
    : m_x(std::move(x)), m_y(std::move(y)) {
    detail::validateFunctionData("PiecewiseLinearFunction", m_x, m_y, 2, "a line needs two points");
    const std::size_t n = m_x.size();
    m_slope_per_s.resize(n);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        m_slope_per_s[i] =
            (m_y[i + 1] - m_y[i]) / std::max(kOpenSimTinySpacing, m_x[i + 1] - m_x[i]);
    }
    m_slope_per_s[n - 1] = m_slope_per_s[n - 2];
}

double PiecewiseLinearFunction::calcValue(double t) const {
    const std::size_t n = m_x.size();
    if (t < m_x[0]) {
        return m_y[0] + (t - m_x[0]) * m_slope_per_s[0];
    }
    if (t > m_x[n - 1]) {
        return m_y[n - 1] + (t - m_x[n - 1]) * m_slope_per_s[n - 1];
    }
    if (std::abs(t - m_x[0]) <= kOpenSimRoundoff) {
        return m_y[0];
    }
    if (std::abs(t - m_x[n - 1]) <= kOpenSimRoundoff) {
        return m_y[n - 1];
    }
    const std::size_t k = detail::findOpenSimInterval(m_x, t);
    return m_y[k] + (t - m_x[k]) * m_slope_per_s[k];
}

double PiecewiseLinearFunction::calcDerivative(double t) const {
    const std::size_t n = m_x.size();
    if (t <= m_x[0]) {
        return m_slope_per_s[0];
    }
    if (t >= m_x[n - 1]) {
        return m_slope_per_s[n - 1];
    }
    return m_slope_per_s[detail::findOpenSimInterval(m_x, t)];
}

std::string PiecewiseLinearFunction::describe() const {
    return describePoints("piecewise linear", m_x, m_y);
}

} // namespace musclesim
