#include "musclesim/physics/Excitation.h"

#include "musclesim/base/ParameterError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace musclesim {

double ExcitationSource::calcDerivative(double) const {
    return std::numeric_limits<double>::quiet_NaN();
}

double ExcitationSource::calcSecondDerivative(double) const {
    return std::numeric_limits<double>::quiet_NaN();
}

ConstantExcitation::ConstantExcitation(double value) : m_value(value) {
    requireParameter(std::isfinite(value), "Constant", "value", value, "a finite value");
}

std::string ConstantExcitation::describe() const {
    return "constant " + formatNumber(m_value);
}

StepExcitation::StepExcitation(const Parameters& parameters) : m_parameters(parameters) {
    const Parameters& p = m_parameters;
    const char* kName = "StepFunction";
    requireParameter(std::isfinite(p.transition_start_time_s), kName, "transition_start_time",
                     p.transition_start_time_s, "a finite time in s");
    requireParameter(std::isfinite(p.transition_end_time_s) &&
                         p.transition_end_time_s != p.transition_start_time_s,
                     kName, "transition_end_time", p.transition_end_time_s,
                     "a finite time in s different from transition_start_time = " +
                         formatNumber(p.transition_start_time_s));
    requireParameter(std::isfinite(p.start_value), kName, "start_value", p.start_value,
                     "a finite value");
    requireParameter(std::isfinite(p.end_value), kName, "end_value", p.end_value, "a finite value");
    m_inverse_duration_per_s = 1.0 / (p.transition_end_time_s - p.transition_start_time_s);
}

std::vector<std::string> StepExcitation::getWarnings() const {
    const Parameters& p = m_parameters;
    if (p.transition_end_time_s > p.transition_start_time_s) {
        return {};
    }
    // OpenSim accepts a reversed step and so does musclesim (refusing it would refuse valid
    // OpenSim models), but in a hand-edited file it is more often a slip: say what it means.
    return {"StepFunction: transition_end_time " + formatNumber(p.transition_end_time_s) +
            " s is before transition_start_time " + formatNumber(p.transition_start_time_s) +
            " s: a reversed step, as in OpenSim (end_value " + formatNumber(p.end_value) +
            " until " + formatNumber(p.transition_end_time_s) + " s, start_value " +
            formatNumber(p.start_value) + " from " + formatNumber(p.transition_start_time_s) +
            " s); swap them for a forward step"};
}

double StepExcitation::calcValue(double time_s) const {
    const Parameters& p = m_parameters;
    const double direction = m_inverse_duration_per_s > 0.0 ? 1.0 : -1.0;
    if ((time_s - p.transition_start_time_s) * direction <= 0.0) {
        return p.start_value;
    }
    if ((time_s - p.transition_end_time_s) * direction >= 0.0) {
        return p.end_value;
    }
    const double xi = std::min(
        1.0, std::max(0.0, (time_s - p.transition_start_time_s) * m_inverse_duration_per_s));
    return p.start_value +
           (p.end_value - p.start_value) * (xi * xi * xi * (10.0 + xi * (6.0 * xi - 15.0)));
}

double StepExcitation::calcDerivative(double time_s) const {
    const Parameters& p = m_parameters;
    const double direction = m_inverse_duration_per_s > 0.0 ? 1.0 : -1.0;
    if ((time_s - p.transition_start_time_s) * direction <= 0.0 ||
        (time_s - p.transition_end_time_s) * direction >= 0.0) {
        return 0.0;
    }
    // Simbody's stepAny derivative in its operation order: (r 30 w²) Δy with w = ξ (ξ − 1).
    const double xi = std::min(
        1.0, std::max(0.0, (time_s - p.transition_start_time_s) * m_inverse_duration_per_s));
    const double w = xi * (xi - 1.0);
    return (m_inverse_duration_per_s * 30.0 * w * w) * (p.end_value - p.start_value);
}

std::string StepExcitation::describe() const {
    const Parameters& p = m_parameters;
    return "step " + formatNumber(p.start_value) + " -> " + formatNumber(p.end_value) + " over [" +
           formatNumber(p.transition_start_time_s) + ", " + formatNumber(p.transition_end_time_s) +
           "] s";
}

} // namespace musclesim
