#include "musclesim/physics/functions/SimmSpline.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/physics/functions/FunctionData.h"

#include <algorithm>
#include <cmath>

namespace musclesim {

namespace {

double spacing(double from, double to) {
    return std::max(kOpenSimTinySpacing, to - from);
}

} // namespace

SimmSpline::SimmSpline(std::vector<double> x, std::vector<double> y)
    : m_x(std::move(x)), m_y(std::move(y)) {
    detail::validateFunctionData("SimmSpline", m_x, m_y, 2, "a spline needs two points");
    const std::size_t n = m_x.size();
    m_b.assign(n, 0.0);
    m_c.assign(n, 0.0);
    m_d.assign(n, 0.0);
    if (n == 2) {
        m_b[0] = m_b[1] = (m_y[1] - m_y[0]) / spacing(m_x[0], m_x[1]);
        return;
    }
    // The tridiagonal system for σ = S''/6, off-diagonal h_i between rows i and i+1 (B9).
    std::vector<double> h(n - 1), delta(n - 1), diagonal(n), rhs(n);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        h[i] = spacing(m_x[i], m_x[i + 1]);
        delta[i] = (m_y[i + 1] - m_y[i]) / h[i];
    }
    diagonal[0] = -h[0];
    diagonal[n - 1] = -h[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i) {
        diagonal[i] = 2.0 * (h[i - 1] + h[i]);
        rhs[i] = delta[i] - delta[i - 1];
    }
    rhs[0] = rhs[n - 1] = 0.0; // n = 3: the single interpolating parabola
    if (n > 3) {
        // Third derivatives at the ends from divided differences (Forsythe, Malcolm, Moler).
        const double d31 = spacing(m_x[1], m_x[3]), d20 = spacing(m_x[0], m_x[2]),
                     d30 = spacing(m_x[0], m_x[3]);
        const double e1 = spacing(m_x[n - 3], m_x[n - 1]), e2 = spacing(m_x[n - 4], m_x[n - 2]),
                     e3 = spacing(m_x[n - 4], m_x[n - 1]);
        rhs[0] = ((delta[2] - delta[1]) / d31 - (delta[1] - delta[0]) / d20) * h[0] * h[0] / d30;
        rhs[n - 1] = -((delta[n - 2] - delta[n - 3]) / e1 - (delta[n - 3] - delta[n - 4]) / e2) *
                     h[n - 2] * h[n - 2] / e3;
    }
    // Elimination without pivoting, then back substitution, as OpenSim.
    for (std::size_t i = 1; i < n; ++i) {
        const double m = h[i - 1] / diagonal[i - 1];
        diagonal[i] -= m * h[i - 1];
        rhs[i] -= m * rhs[i - 1];
    }
    std::vector<double>& sigma = rhs;
    sigma[n - 1] = rhs[n - 1] / diagonal[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) {
        sigma[i] = (rhs[i] - h[i] * sigma[i + 1]) / diagonal[i];
    }
    m_b[n - 1] = delta[n - 2] + h[n - 2] * (sigma[n - 2] + 2.0 * sigma[n - 1]);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        m_b[i] = delta[i] - h[i] * (sigma[i + 1] + 2.0 * sigma[i]);
        m_d[i] = (sigma[i + 1] - sigma[i]) / h[i];
        m_c[i] = 3.0 * sigma[i];
    }
    m_c[n - 1] = 3.0 * sigma[n - 1];
    m_d[n - 1] = m_d[n - 2];
}

std::size_t SimmSpline::findPiece(double t) const {
    return m_x.size() < 3 ? 0 : detail::findOpenSimInterval(m_x, t);
}

double SimmSpline::calcValue(double t) const {
    const std::size_t n = m_x.size();
    if (t < m_x[0]) {
        return m_y[0] + (t - m_x[0]) * m_b[0];
    }
    if (t > m_x[n - 1]) {
        return m_y[n - 1] + (t - m_x[n - 1]) * m_b[n - 1];
    }
    if (std::abs(t - m_x[0]) <= kOpenSimRoundoff) {
        return m_y[0];
    }
    if (std::abs(t - m_x[n - 1]) <= kOpenSimRoundoff) {
        return m_y[n - 1];
    }
    const std::size_t k = findPiece(t);
    const double dx = t - m_x[k];
    return m_y[k] + dx * (m_b[k] + dx * (m_c[k] + dx * m_d[k]));
}

double SimmSpline::calcDerivative(double t) const {
    const std::size_t n = m_x.size();
    if (t < m_x[0] || std::abs(t - m_x[0]) <= kOpenSimRoundoff) {
        return m_b[0];
    }
    if (t > m_x[n - 1] || std::abs(t - m_x[n - 1]) <= kOpenSimRoundoff) {
        return m_b[n - 1];
    }
    const std::size_t k = findPiece(t);
    const double dx = t - m_x[k];
    return m_b[k] + dx * (2.0 * m_c[k] + 3.0 * dx * m_d[k]);
}

double SimmSpline::calcSecondDerivative(double t) const {
    const std::size_t n = m_x.size();
    if (t < m_x[0] || t > m_x[n - 1]) {
        return 0.0;
    }
    const std::size_t k = findPiece(t);
    return 2.0 * m_c[k] + 6.0 * (t - m_x[k]) * m_d[k];
}

std::string SimmSpline::describe() const {
    return "spline through " + std::to_string(m_x.size()) + " points over [" +
           formatNumber(m_x.front()) + ", " + formatNumber(m_x.back()) + "] s";
}

} // namespace musclesim
