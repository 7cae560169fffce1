#include "musclesim/physics/functions/ClosedFormFunctions.h"

#include "musclesim/base/NumberText.h"
#include "musclesim/base/ParameterError.h"

#include <cmath>

namespace musclesim {

namespace {

void requireFiniteCoefficients(const char* function, const std::vector<double>& coefficients) {
    for (std::size_t i = 0; i < coefficients.size(); ++i) {
        requireParameter(std::isfinite(coefficients[i]), function,
                         ("coefficients[" + std::to_string(i) + "]").c_str(), coefficients[i],
                         "a finite value");
    }
}

std::string listNumbers(const std::vector<double>& values) {
    std::string text;
    for (double v : values) {
        text += (text.empty() ? "" : " ") + formatNumber(v);
    }
    return text;
}

} // namespace

LinearFunction::LinearFunction(std::vector<double> coefficients)
    : m_coefficients(std::move(coefficients)) {
    if (m_coefficients.size() != 2) {
        throw InvalidParameterError("LinearFunction: coefficients has " +
                                    std::to_string(m_coefficients.size()) + " values ('" +
                                    listNumbers(m_coefficients) +
                                    "'); it takes exactly two, slope and intercept");
    }
    requireFiniteCoefficients("LinearFunction", m_coefficients);
}

double LinearFunction::calcValue(double t) const {
    return (0.0 + t * m_coefficients[0]) + m_coefficients[1]; // Simbody's Function::Linear
}

std::string LinearFunction::describe() const {
    return "linear " + formatNumber(m_coefficients[0]) + " t + " + formatNumber(m_coefficients[1]);
}

PolynomialFunction::PolynomialFunction(std::vector<double> coefficients)
    : m_coefficients(std::move(coefficients)) {
    if (m_coefficients.empty()) {
        throw InvalidParameterError(
            "PolynomialFunction: coefficients is empty; it needs at least one value");
    }
    requireFiniteCoefficients("PolynomialFunction", m_coefficients);
}

double PolynomialFunction::calcValue(double t) const {
    double value = 0.0;
    for (double c : m_coefficients) {
        value = value * t + c;
    }
    return value;
}

double PolynomialFunction::calcDerivative(double t) const {
    // Horner on the derivative's coefficients (N − i) c_i.
    const std::size_t degree = m_coefficients.size() - 1;
    double value = 0.0;
    for (std::size_t i = 0; i < degree; ++i) {
        value = value * t + static_cast<double>(degree - i) * m_coefficients[i];
    }
    return value;
}

std::string PolynomialFunction::describe() const {
    return "polynomial (" + listNumbers(m_coefficients) + ")";
}

SineFunction::SineFunction(const Parameters& parameters) : m_parameters(parameters) {
    const Parameters& p = m_parameters;
    requireParameter(std::isfinite(p.amplitude), "Sine", "amplitude", p.amplitude,
                     "a finite value");
    requireParameter(std::isfinite(p.omega), "Sine", "omega", p.omega, "a finite value in rad/s");
    requireParameter(std::isfinite(p.phase), "Sine", "phase", p.phase, "a finite angle in rad");
    requireParameter(std::isfinite(p.offset), "Sine", "offset", p.offset, "a finite value");
}

double SineFunction::calcValue(double t) const {
    const Parameters& p = m_parameters;
    return p.amplitude * std::sin(p.omega * t + p.phase) + p.offset;
}

double PolynomialFunction::calcSecondDerivative(double t) const {
    // Horner on the second derivative's coefficients (N − i)(N − i − 1) c_i.
    const std::size_t degree = m_coefficients.size() - 1;
    double value = 0.0;
    for (std::size_t i = 0; i + 1 < degree; ++i) {
        value =
            value * t + static_cast<double>((degree - i) * (degree - i - 1)) * m_coefficients[i];
    }
    return value;
}

double SineFunction::calcSecondDerivative(double t) const {
    const Parameters& p = m_parameters;
    return p.amplitude * p.omega * p.omega * std::sin(p.omega * t + p.phase + M_PI);
}

double SineFunction::calcDerivative(double t) const {
    const Parameters& p = m_parameters;
    // OpenSim's n-th derivative A ω^n sin(ω t + φ + n π/2), for n = 1.
    return p.amplitude * p.omega * std::sin(p.omega * t + p.phase + M_PI / 2.0);
}

std::string SineFunction::describe() const {
    const Parameters& p = m_parameters;
    return "sine " + formatNumber(p.amplitude) + " sin(" + formatNumber(p.omega) + " t + " +
           formatNumber(p.phase) + ") + " + formatNumber(p.offset);
}

MultiplierFunction::MultiplierFunction(std::shared_ptr<const ExcitationSource> function,
                                       double scale)
    : m_function(std::move(function)), m_scale(scale) {
    if (!m_function) {
        throw InvalidParameterError("MultiplierFunction: function is missing; it multiplies one");
    }
    requireParameter(std::isfinite(scale), "MultiplierFunction", "scale", scale, "a finite value");
}

double MultiplierFunction::calcValue(double t) const {
    return m_function->calcValue(t) * m_scale;
}

double MultiplierFunction::calcDerivative(double t) const {
    return m_function->calcDerivative(t) * m_scale;
}

double MultiplierFunction::calcSecondDerivative(double t) const {
    return m_function->calcSecondDerivative(t) * m_scale;
}

std::vector<double> MultiplierFunction::getDiscontinuityTimes() const {
    return m_function->getDiscontinuityTimes();
}

std::string MultiplierFunction::describe() const {
    return formatNumber(m_scale) + " x (" + m_function->describe() + ")";
}

} // namespace musclesim
