#include "musclesim/physics/ActivationDynamics.h"

#include "musclesim/base/NumericConstants.h"
#include "musclesim/base/ParameterError.h"

#include <algorithm>

namespace musclesim {

namespace {
constexpr const char* kComponent = "ActivationDynamics";

double clamp(double low, double value, double high) {
    return std::min(high, std::max(low, value));
}
} // namespace

const char* toString(ActivationFormulation formulation) {
    switch (formulation) {
    case ActivationFormulation::OpenSim45:
        return "opensim45";
    case ActivationFormulation::ClampedExcitation:
        return "clamped_excitation";
    case ActivationFormulation::NormalizedActivation:
        return "normalized_activation";
    }
    return "unknown";
}

ActivationFormulation parseActivationFormulation(const std::string& name) {
    for (ActivationFormulation formulation :
         {ActivationFormulation::OpenSim45, ActivationFormulation::ClampedExcitation,
          ActivationFormulation::NormalizedActivation}) {
        if (name == toString(formulation)) {
            return formulation;
        }
    }
    throw InvalidParameterError("activation formulation '" + name +
                                "' is not allowed; it must be opensim45 (OpenSim 4.5.2's code), "
                                "clamped_excitation (OpenSim's documentation) or "
                                "normalized_activation (the study's Eq. 2-4)");
}

ActivationDynamics::ActivationDynamics() : ActivationDynamics(ActivationParameters{}) {}

ActivationDynamics::ActivationDynamics(const ActivationParameters& parameters)
    : m_parameters(parameters) {
    const ActivationParameters& p = m_parameters;
    // OpenSim's own bounds (docs/PHYSICS.md §2): time constants at least SignificantReal, a_min at
    // most 1 − SignificantReal. NaN fails every comparison and is rejected too.
    requireParameter(p.activation_time_constant_s >= kSignificantReal, kComponent,
                     "activation_time_constant", p.activation_time_constant_s,
                     "activation_time_constant > 0 s (at least 2e-14 s)");
    requireParameter(p.deactivation_time_constant_s >= kSignificantReal, kComponent,
                     "deactivation_time_constant", p.deactivation_time_constant_s,
                     "deactivation_time_constant > 0 s (at least 2e-14 s)");
    requireParameter(p.minimum_activation >= 0.0 && p.minimum_activation <= 1.0 - kSignificantReal,
                     kComponent, "minimum_activation", p.minimum_activation,
                     "0 <= minimum_activation < 1");
    requireParameter(p.time_constant_offset > 0.0, kComponent, "time_constant_offset",
                     p.time_constant_offset, "time_constant_offset > 0 (Thelen 2003: 0.5)");
    requireParameter(p.time_constant_offset + p.time_constant_slope > 0.0, kComponent,
                     "time_constant_slope", p.time_constant_slope,
                     "time_constant_slope > -time_constant_offset = " +
                         formatNumber(-p.time_constant_offset) + " (Thelen 2003: 1.5)");
    m_normalization = 1.0 / (1.0 - p.minimum_activation);
}

double ActivationDynamics::clampActivation(double activation) const {
    return clamp(m_parameters.minimum_activation, activation, 1.0);
}

namespace {
/// The two quantities every formulation reduces to: x (what τ and the error use) and u_d (the
/// driving excitation).
struct DrivingTerms {
    double x;
    double excitation;
};
} // namespace

static DrivingTerms calcDrivingTerms(const ActivationParameters& p, double normalization,
                                     double activation, double excitation) {
    const double clamped = clamp(p.minimum_activation, activation, 1.0);
    switch (p.formulation) {
    case ActivationFormulation::ClampedExcitation:
        return {clamped, clamp(p.minimum_activation, excitation, 1.0)};
    case ActivationFormulation::NormalizedActivation:
        return {(clamped - p.minimum_activation) * normalization, excitation};
    case ActivationFormulation::OpenSim45:
        break;
    }
    return {clamped, excitation};
}

static double timeConstantFor(const ActivationParameters& p, const DrivingTerms& terms) {
    const double factor = p.time_constant_offset + p.time_constant_slope * terms.x;
    // Strict '>' as in OpenSim: equal excitation and activation use the deactivation branch.
    return terms.excitation > terms.x ? p.activation_time_constant_s * factor
                                      : p.deactivation_time_constant_s / factor;
}

double ActivationDynamics::calcTimeConstant(double activation, double excitation) const {
    return timeConstantFor(m_parameters,
                           calcDrivingTerms(m_parameters, m_normalization, activation, excitation));
}

double ActivationDynamics::calcDerivative(double activation, double excitation) const {
    const DrivingTerms terms =
        calcDrivingTerms(m_parameters, m_normalization, activation, excitation);
    return (terms.excitation - terms.x) / timeConstantFor(m_parameters, terms);
}

double ActivationDynamics::calcSteadyStateActivation(double excitation) const {
    const ActivationParameters& p = m_parameters;
    switch (p.formulation) {
    case ActivationFormulation::ClampedExcitation:
        return clamp(p.minimum_activation, excitation, 1.0);
    case ActivationFormulation::NormalizedActivation:
        return clamp(p.minimum_activation,
                     p.minimum_activation + excitation * (1.0 - p.minimum_activation), 1.0);
    case ActivationFormulation::OpenSim45:
        break;
    }
    return clamp(p.minimum_activation, excitation, 1.0);
}

} // namespace musclesim
