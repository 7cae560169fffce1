#include "musclesim/simbody/GcvSpline.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/physics/functions/FunctionData.h"

#include <Simbody.h>
#include <simmath/internal/GCVSPLUtil.h>
#include <simmath/internal/SplineFitter.h>

#include <algorithm>
#include <cmath>

namespace musclesim {

namespace {
constexpr int kMaxHalfOrder = 4; // OpenSim's GCVSpline: up to degree 7
}

GcvSpline::GcvSpline(int half_order, std::vector<double> x, std::vector<double> y,
                     double error_variance)
    : m_half_order(half_order), m_error_variance(error_variance), m_x(std::move(x)),
      m_y(std::move(y)) {
    requireParameter(half_order >= 1 && half_order <= kMaxHalfOrder, "GCVSpline", "half_order",
                     half_order, "1 (linear), 2 (cubic), 3 (quintic) or 4 (heptic)");
    requireParameter(!std::isnan(error_variance), "GCVSpline", "error_variance", error_variance,
                     ">= 0 (0 interpolates), or < 0 to choose the smoothing by cross-validation");
    const std::string why = "a degree-" + std::to_string(getDegree()) + " spline needs 2 x " +
                            std::to_string(half_order) + " points";
    detail::validateFunctionData("GCVSpline", m_x, m_y, 2 * static_cast<std::size_t>(half_order),
                                 why.c_str());
    const int n = static_cast<int>(m_x.size());
    SimTK::Vector x_vector(n), y_vector(n);
    for (int i = 0; i < n; ++i) {
        x_vector[i] = m_x[i];
        y_vector[i] = m_y[i];
    }
    // As OpenSim's GCVSpline: a negative error variance asks GCVSPL to choose the smoothing.
    SimTK::SplineFitter<SimTK::Real> fitter =
        error_variance < 0.0
            ? SimTK::SplineFitter<SimTK::Real>::fitFromGCV(getDegree(), x_vector, y_vector)
            : SimTK::SplineFitter<SimTK::Real>::fitFromErrorVariance(getDegree(), x_vector,
                                                                     y_vector, error_variance);
    const SimTK::Vector& values = fitter.getSpline().getControlPointValues();
    m_coefficients.resize(n);
    for (int i = 0; i < n; ++i) {
        m_coefficients[i] = values[i];
    }
}

double GcvSpline::evaluate(int derivative_order, double t) const {
    // Woltring's SPLDER through Simbody's export, as GCVSPLUtil::splder calls it but without its
    // debug-build range assertion, so beyond the data the spline continues as OpenSim's does.
    if (std::isnan(t)) {
        return t;
    }
    int order = derivative_order, m = m_half_order, n = static_cast<int>(m_x.size());
    // SPLDER's starting guess for the interval (its result does not depend on it), kept in
    // range so a time far outside the data does not overflow the int.
    const double guess = std::ceil(n * (t - m_x[0]) / (m_x[n - 1] - m_x[0]));
    int interval = static_cast<int>(std::min(static_cast<double>(n), std::max(0.0, guess)));
    double workspace[2 * kMaxHalfOrder];
    double time = t;
    return SimTK_splder_(&order, &m, &n, &time, m_x.data(), m_coefficients.data(), &interval,
                         workspace, 1);
}

double GcvSpline::calcValue(double t) const {
    return evaluate(0, t);
}

double GcvSpline::calcDerivative(double t) const {
    return evaluate(1, t);
}

double GcvSpline::calcSecondDerivative(double t) const {
    return evaluate(2, t);
}

std::string GcvSpline::describe() const {
    return "GCV spline of degree " + std::to_string(getDegree()) + " through " +
           std::to_string(m_x.size()) + " points over [" + formatNumber(m_x.front()) + ", " +
           formatNumber(m_x.back()) + "] s";
}

} // namespace musclesim
