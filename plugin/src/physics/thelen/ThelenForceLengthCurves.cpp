#include "musclesim/physics/thelen/ThelenForceLengthCurves.h"

#include "musclesim/base/ParameterError.h"

#include <cmath>

namespace musclesim {

namespace {
constexpr const char* kComponent = "Thelen2003Muscle";
/// The toe's force at its end and the exponent's factor: Thelen 2003's 0.33 and 3.
constexpr double kToeEndForce = 0.33;
constexpr double kToeShape = 3.0;
} // namespace

ThelenActiveForceLengthCurve::ThelenActiveForceLengthCurve(double shape) : m_shape(shape) {
    requireParameter(shape > 0.0 && std::isfinite(shape), kComponent, "KshapeActive", shape,
                     "KshapeActive > 0");
}

double ThelenActiveForceLengthCurve::calcValue(double l) const {
    return std::exp(-(l - 1.0) * (l - 1.0) / m_shape);
}

double ThelenActiveForceLengthCurve::calcDerivative(double l) const {
    // As OpenSim writes it: the factors in this order, so the doubles are its.
    return -2.0 * (l - 1.0) * (1.0 / m_shape) * std::exp(-(l - 1.0) * (l - 1.0) * (1.0 / m_shape));
}

ThelenFiberForceLengthCurve::ThelenFiberForceLengthCurve(double strain_at_one_norm_force,
                                                         double shape)
    : m_strain_at_one_norm_force(strain_at_one_norm_force), m_shape(shape) {
    requireParameter(strain_at_one_norm_force > 0.0 && std::isfinite(strain_at_one_norm_force),
                     kComponent, "FmaxMuscleStrain", strain_at_one_norm_force,
                     "FmaxMuscleStrain > 0");
    requireParameter(shape > 0.0 && std::isfinite(shape), kComponent, "KshapePassive", shape,
                     "KshapePassive > 0");
}

double ThelenFiberForceLengthCurve::calcValue(double l) const {
    if (!(l > 1.0)) {
        return 0.0;
    }
    return (std::exp(m_shape * (l - 1.0) / m_strain_at_one_norm_force) - 1.0) /
           (std::exp(m_shape) - 1.0);
}

double ThelenFiberForceLengthCurve::calcDerivative(double l) const {
    if (!(l > 1.0)) {
        return 0.0;
    }
    return m_shape * (1.0 / m_strain_at_one_norm_force) *
           std::exp(m_shape * (l - 1.0) * (1.0 / m_strain_at_one_norm_force)) /
           (std::exp(m_shape) - 1.0);
}

ThelenTendonForceLengthCurve::ThelenTendonForceLengthCurve(double strain_at_one_norm_force)
    : m_strain_at_one_norm_force(strain_at_one_norm_force) {
    requireParameter(strain_at_one_norm_force > 0.0 && std::isfinite(strain_at_one_norm_force),
                     kComponent, "FmaxTendonStrain", strain_at_one_norm_force,
                     "FmaxTendonStrain > 0");
    const double e3 = std::exp(3.0);
    m_toe_end_strain = ((99.0 * strain_at_one_norm_force) * e3) / ((166.0 * e3) - 67.0);
    m_linear_stiffness = ((67.0 / 100.0) * 1.0) / (strain_at_one_norm_force - m_toe_end_strain);
}

double ThelenTendonForceLengthCurve::calcValue(double l) const {
    const double x = l - 1.0;
    if (x > m_toe_end_strain) {
        return m_linear_stiffness * (x - m_toe_end_strain) + kToeEndForce;
    }
    if (x > 0.0) {
        return (kToeEndForce / (std::exp(kToeShape) - 1.0)) *
               (std::exp(kToeShape * x / m_toe_end_strain) - 1.0);
    }
    return 0.0;
}

double ThelenTendonForceLengthCurve::calcDerivative(double l) const {
    const double x = l - 1.0;
    if (x > m_toe_end_strain) {
        return m_linear_stiffness;
    }
    if (x > 0.0) {
        return (kToeEndForce / (std::exp(kToeShape) - 1.0)) * (kToeShape / m_toe_end_strain) *
               std::exp(kToeShape * x / m_toe_end_strain);
    }
    return 0.0;
}

} // namespace musclesim
