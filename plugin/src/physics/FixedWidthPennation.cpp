#include "musclesim/physics/FixedWidthPennation.h"

#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"
#include "musclesim/base/PhysicalRange.h"

#include <cmath>
#include <stdexcept>

namespace musclesim {

namespace {
constexpr double kHalfPi = 1.5707963267948966;
}

FixedWidthPennation::FixedWidthPennation(const char* muscle_name, double optimal_fiber_length_m,
                                         double pennation_angle_at_optimal_rad,
                                         double maximum_pennation_angle_rad)
    : m_maximum_pennation_angle_rad(maximum_pennation_angle_rad) {
    requireParameter(optimal_fiber_length_m > 0.0, muscle_name, "optimal_fiber_length",
                     optimal_fiber_length_m, "optimal_fiber_length > 0 m");
    requireWithin(kMuscleLengthRange, muscle_name, "optimal_fiber_length", optimal_fiber_length_m);
    requireParameter(pennation_angle_at_optimal_rad >= 0.0 &&
                         pennation_angle_at_optimal_rad <= kHalfPi - kSignificantReal,
                     muscle_name, "pennation_angle_at_optimal", pennation_angle_at_optimal_rad,
                     "0 <= pennation_angle_at_optimal < pi/2 rad");
    requireParameter(maximum_pennation_angle_rad >= 0.0 && maximum_pennation_angle_rad <= kHalfPi,
                     muscle_name, "maximum_pennation_angle", maximum_pennation_angle_rad,
                     "0 <= maximum_pennation_angle <= pi/2 rad");
    m_height_m = optimal_fiber_length_m * std::sin(pennation_angle_at_optimal_rad);
    m_sin_maximum_pennation_angle = std::sin(maximum_pennation_angle_rad);
    m_minimum_fiber_length_m = maximum_pennation_angle_rad > kSignificantReal
                                   ? m_height_m / m_sin_maximum_pennation_angle
                                   : 0.01 * optimal_fiber_length_m;
    m_minimum_fiber_length_along_tendon_m =
        m_minimum_fiber_length_m * std::cos(maximum_pennation_angle_rad);
    m_pennated = pennation_angle_at_optimal_rad > kEpsilon;
}

double FixedWidthPennation::calcPennationAngle(double fiber_length_m) const {
    if (!m_pennated) {
        return 0.0;
    }
    if (fiber_length_m > m_minimum_fiber_length_m) {
        const double sine = m_height_m / fiber_length_m;
        return sine < m_sin_maximum_pennation_angle ? std::asin(sine)
                                                    : m_maximum_pennation_angle_rad;
    }
    return m_maximum_pennation_angle_rad;
}

double FixedWidthPennation::calcPennationAngleLengthDerivative(double fiber_length_m) const {
    if (!(fiber_length_m > m_height_m)) {
        throw std::domain_error("pennation: fiber length " + formatNumber(fiber_length_m) +
                                " m is not longer than the parallelogram height " +
                                formatNumber(m_height_m) + " m");
    }
    const double ratio = m_height_m / fiber_length_m;
    return -(ratio / fiber_length_m) / std::sqrt(1.0 - ratio * ratio);
}

double FixedWidthPennation::calcPennationAngularVelocity(double fiber_length_m,
                                                         double fiber_velocity_mps,
                                                         double pennation_angle_rad) const {
    if (!m_pennated) {
        return 0.0;
    }
    if (!(fiber_length_m > 0.0)) {
        throw std::domain_error("pennation: fiber length " + formatNumber(fiber_length_m) +
                                " m is not positive");
    }
    return -(fiber_velocity_mps / fiber_length_m) * std::tan(pennation_angle_rad);
}

double FixedWidthPennation::calcFiberLengthFromPath(double path_length_m,
                                                    double tendon_length_m) const {
    const double along_tendon_m = path_length_m - tendon_length_m;
    if (along_tendon_m >= m_minimum_fiber_length_along_tendon_m) {
        return std::sqrt(m_height_m * m_height_m + along_tendon_m * along_tendon_m);
    }
    return m_minimum_fiber_length_m;
}

} // namespace musclesim
